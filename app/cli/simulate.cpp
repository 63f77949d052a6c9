// simulate: the preset's bug world stepped N times, its states as JSON Lines.
#include "commands.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "bugs/world.h"
#include "cli.h"
#include "drive/drive.h"
#include "motion_options.h"
#include "output.h"
#include "preset/preset.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// One JSON Lines record of the world's state: every bug, its feet in world coordinates.
void appendWorldState(ChunkedOutput& output, const BugWorld& world) {
    std::string& text = output.text;
    text += "{\"step\":";
    text += std::to_string(world.step);
    text += ",\"bugs\":[";
    const auto legs = static_cast<std::size_t>(world.legsPerBug);
    for (std::size_t i = 0; i < world.bugCount(); ++i) {
        const BugBody& b = world.bodies[i];
        text += i == 0 ? "{\"id\":" : ",{\"id\":";
        text += std::to_string(i);
        const std::pair<const char*, double> fields[] = {
            {",\"x\":", b.x},   {",\"y\":", b.y},   {",\"heading\":", b.heading},
            {",\"vx\":", b.vx}, {",\"vy\":", b.vy}, {",\"omega\":", b.omega}};
        for (const auto& [name, value] : fields) {
            text += name;
            appendNumber(text, value);
        }
        text += world.outStep[i] >= 0 ? ",\"out\":true,\"feet\":[" : ",\"out\":false,\"feet\":[";
        for (std::size_t k = 0; k < legs; ++k) {
            const Foot& f = world.feet[i * legs + k];
            text += k == 0 ? "{\"x\":" : ",{\"x\":";
            appendNumber(text, f.x);
            text += ",\"y\":";
            appendNumber(text, f.y);
            text += ",\"z\":";
            appendNumber(text, f.z);
            text += f.state == FootState::ToeDown ? ",\"down\":true}" : ",\"down\":false}";
        }
        text += "]}";
        output.pass();
    }
    text += "]}\n";
}

// The last line: steps, the bugs that are out (in the order they left, ties by id), the winner
// of the match (null while there is none) and the state hash.
void appendSummary(std::string& text, const BugWorld& world) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < world.bugCount(); ++i)
        if (world.outStep[i] >= 0) out.push_back(i);
    std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) {
        return world.outStep[a] < world.outStep[b];
    });
    text += "{\"summary\":{\"steps\":";
    text += std::to_string(world.step);
    text += ",\"out\":[";
    for (std::size_t k = 0; k < out.size(); ++k) {
        if (k > 0) text += ',';
        text += std::to_string(out[k]);
    }
    text += "],\"winner\":";
    if (world.match.winner == MatchWinner::None) {
        text += "null";
    } else {
        appendString(text, matchWinnerName(world.match.winner));
    }
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(stateHash(world)));
    text += ",\"state_hash\":\"";
    text += hash;
    text += "\"}}\n";
}

int runSimulate(const Arguments& args, std::ostream& out, std::ostream& err) {
    if (!hasOption(args, "steps")) throw UsageError("--steps N is required");
    const long long steps = integerOption(args, "steps", 0, 0, 1'000'000'000);
    const long long every = integerOption(args, "every", 1, 0, 1'000'000'000);
    const int threads = static_cast<int>(integerOption(args, "threads", 0, 1, 64));
    std::optional<long long> bugs;
    if (hasOption(args, "bugs")) {
        bugs = integerOption(args, "bugs", 0, 0, std::numeric_limits<long long>::max());
        // Checked before anything is built: a world of ten million bugs takes 8 GB.
        if (*bugs > static_cast<long long>(bug_limits::kMaxBugs)) {
            char memory[32];
            std::snprintf(memory, sizeof memory, "%.1f GB",
                          static_cast<double>(bug_limits::kMaxBugs * bug_limits::kBugBytes) * 1e-9);
            err << "error: --bugs " << *bugs << " asks for more bugs than the limit of "
                << bug_limits::kMaxBugs << " of one world (about " << memory << "); lower --bugs\n";
            return kExitUsage;
        }
    }
    std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->bugs) {
        err << "error: " << presetLabel(args)
            << ": has no bugs section; simulate needs a bug world\n";
        return kExitUsage;
    }
    BugWorldSpec spec = std::move(*preset->bugs);
    if (bugs) {
        if (spec.recording)
            err << "warning: --bugs: the preset's recording (of bug " << spec.recording->bug
                << ") is not replayed: the bugs are replaced by random ones\n";
        spec = randomWorldSpec(spec, static_cast<std::size_t>(*bugs), spec.seed);
        if (const std::optional<FieldError> error = validate(spec)) {
            err << "error: --bugs: the random world does not fit the preset's parameters: "
                << error->toString() << '\n';
            return kExitUsage;
        }
    }
    BugWorld world = makeWorld(spec);
    const BugParams params = spec.params();
    // The paths and the recording set their targets before every step, as in the editor.
    const Drive drive = makeDrive(spec);
    StepOptions options;
    options.threads = threads;

    ChunkedOutput output(out);
    for (long long k = 0;; ++k) {
        if (every > 0 && k % every == 0) appendWorldState(output, world);
        if (!output.pass() || k == steps) break;
        applyDrive(drive, world, params.dt);
        if (const std::optional<FieldError> error = stepWorld(world, params, options)) {
            err << "error: " << error->toString() << '\n';  // cannot happen for a valid preset
            return kExitFailure;
        }
    }
    appendSummary(output.text, world);
    return output.finish(err) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "Steps the preset's bug world (its bugs section, docs/bugs.md) N times by its dt and prints\n"
    "JSON Lines: the state at step 0 and every K steps after, then a summary line. Paths and a\n"
    "recording are replayed: before every step, the bugs that follow a path and the recorded\n"
    "bug get their targets as in the editor (docs/bugs.md, \"Paths and recordings\").\n\n"
    "output: "
    "{\"step\":k,\"bugs\":[{\"id\":i,\"x\":..,\"y\":..,\"heading\":..,\"vx\":..,\"vy\":..,\n"
    "         \"omega\":..,\"out\":false,\"feet\":[{\"x\":..,\"y\":..,\"z\":..,\"down\":true}, "
    "...]}, ...]}\n"
    "        {\"summary\":{\"steps\":N,\"out\":[ids],\"winner\":\"user\"|\"sumo\"|\"draw\"|null,\n"
    "         \"state_hash\":\"<16 hex digits>\"}}\n"
    "World coordinates, z up; heading in radians, velocities per frame. out lists the bugs that\n"
    "left the ring, in the order they left; winner is null while no match has ended. The state\n"
    "hash (FNV-1a over the bits of the state) is the same for every run and thread count.\n"
    "--bugs N keeps the preset's world, parameters, seed and dt and replaces its bugs by N\n"
    "random ones (docs/bugs.md, \"Random worlds\"), for scale tests; they follow no path, and\n"
    "a recording is dropped, with a warning.\n";

}  // namespace

Command simulateCommand() {
    return {
        .name = "simulate",
        .summary = "step the preset's bug world and print its states as JSON Lines",
        .options =
            {{"steps", "N", "steps to take, 0 to 1000000000 (required)"},
             {"every", "K", "print the state every K steps (default 1); 0: the summary only"},
             {"threads", "T", "threads to share the bugs between, 1 to 64 (default: every core)"},
             {"bugs", "N", "replace the preset's bugs by N random ones (seeded), 0 to 1000000"}},
        .handler = runSimulate,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
