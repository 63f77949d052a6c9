// The CSV of a motion and of a bug world, read back: every number equals the one computed here
// on its own, bit for bit (the shortest round-trip form reads back as the same double).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <sstream>

#include "bugs/make_world.h"
#include "bugs/step.h"
#include "drive/drive.h"
#include "export/export.h"
#include "export_support.h"
#include "motion/motion.h"
#include "motion/timing.h"

namespace motionlab::test {
namespace {

struct Csv {
    std::string header;
    std::vector<std::vector<std::string>> rows;
};

Csv parseCsv(const std::string& text) {
    Csv csv;
    std::istringstream in(text);
    std::string line;
    EXPECT_TRUE(std::getline(in, csv.header));
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::size_t begin = 0;
        while (true) {
            const std::size_t end = line.find(',', begin);
            cells.push_back(line.substr(begin, end == std::string::npos ? end : end - begin));
            if (end == std::string::npos) break;
            begin = end + 1;
        }
        csv.rows.push_back(std::move(cells));
    }
    EXPECT_TRUE(text.empty() || text.back() == '\n');
    return csv;
}

// The cell as a double; fails the test unless the whole cell is a number.
double number(const std::string& cell) {
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    EXPECT_TRUE(!cell.empty() && *end == '\0') << "'" << cell << "'";
    return v;
}

#define EXPECT_SAME_BITS(a, b)                                                  \
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) \
        << (a) << " vs " << (b)

TEST(MotionCsv, EveryRowIsTheMotionAtItsSampleBitForBit) {
    for (const char* name : {"default.json", "flying-loop.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        ExportSettings settings;
        settings.fps = 30.0;
        settings.duration = 1.7;
        const ExportResult result =
            buildExport(preset, nullptr, ExportFormat::Csv, settings, "test.json");
        ASSERT_TRUE(result.ok()) << result.error;
        EXPECT_EQ(result.nodes, 0u);
        const Csv csv = parseCsv(result.bytes);
        EXPECT_EQ(csv.header, "u,time,px,py,pz,qx,qy,qz,qw");
        // 0, 1/30, ..., 51/30 = 1.7 is whole: 52 rows.
        ASSERT_EQ(csv.rows.size(), 52u);
        EXPECT_EQ(result.frames, 52);

        Motion motion;
        motion.update(preset.motion);
        TimingMap timing;
        timing.assign(preset.motion, 1.7);
        Quat previous(1, 0, 0, 0);
        for (std::size_t k = 0; k < csv.rows.size(); ++k) {
            const std::vector<std::string>& row = csv.rows[k];
            ASSERT_EQ(row.size(), 9u);
            const double t = k + 1 == csv.rows.size() ? 1.7 : static_cast<double>(k) / 30.0;
            const double u = timing.parameter(t);
            const Pose pose = motion.evaluate(u);
            Quat q = pose.rotation();
            if (k > 0 && glm::dot(q, previous) < 0.0) q = -q;
            previous = q;
            const double expected[] = {u, t, pose.O.x, pose.O.y, pose.O.z, q.x, q.y, q.z, q.w};
            for (std::size_t c = 0; c < 9; ++c)
                EXPECT_SAME_BITS(number(row[c]), expected[c]);
        }
    }
}

TEST(BugsCsv, EveryRowIsABugAtAKeyStepBitForBit) {
    for (const char* name : {"sumo-ring.json", "path-walk.json", "forest.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        const BugWorldSpec& spec = *preset.bugs;
        ExportSettings settings;
        settings.content = ExportContent::Bugs;
        settings.fps = 15.0;  // every 4 steps
        settings.steps = 30;  // keys 0, 4, ..., 28, then 30
        const ExportResult result =
            buildExport(preset, nullptr, ExportFormat::Csv, settings, "test.json");
        ASSERT_TRUE(result.ok()) << result.error;
        const Csv csv = parseCsv(result.bytes);
        const auto legs = static_cast<std::size_t>(spec.gait.legs);
        std::string header = "step,time,id,x,y,heading,vx,vy,omega,out";
        for (std::size_t f = 0; f < legs; ++f)
            for (const char* field : {"_x", "_y", "_z", "_down"})
                header += ",foot" + std::to_string(f) + field;
        EXPECT_EQ(csv.header, header);
        const std::size_t bugs = spec.bugs.size();
        ASSERT_EQ(csv.rows.size(), 9 * bugs);
        EXPECT_EQ(result.frames, 9);

        BugWorld world = makeWorld(spec);
        const BugParams params = spec.params();
        const Drive drive = makeDrive(spec);
        std::size_t row = 0;
        for (long long s = 0; s <= 30; ++s) {
            if (s % 4 == 0 || s == 30) {
                for (std::size_t i = 0; i < bugs; ++i, ++row) {
                    const std::vector<std::string>& cells = csv.rows[row];
                    ASSERT_EQ(cells.size(), 10 + 4 * legs);
                    EXPECT_EQ(cells[0], std::to_string(s));
                    EXPECT_SAME_BITS(number(cells[1]), static_cast<double>(s) / 60.0);
                    EXPECT_EQ(cells[2], std::to_string(i));
                    const BugBody& b = world.bodies[i];
                    const double body[] = {b.x, b.y, b.heading, b.vx, b.vy, b.omega};
                    for (std::size_t c = 0; c < 6; ++c)
                        EXPECT_SAME_BITS(number(cells[3 + c]), body[c]);
                    EXPECT_EQ(cells[9], world.outStep[i] >= 0 ? "1" : "0");
                    for (std::size_t f = 0; f < legs; ++f) {
                        const Foot& foot = world.feet[i * legs + f];
                        EXPECT_SAME_BITS(number(cells[10 + 4 * f]), foot.x);
                        EXPECT_SAME_BITS(number(cells[11 + 4 * f]), foot.y);
                        EXPECT_SAME_BITS(number(cells[12 + 4 * f]), foot.z);
                        EXPECT_EQ(cells[13 + 4 * f], foot.state == FootState::ToeDown ? "1" : "0");
                    }
                }
            }
            if (s == 30) break;
            applyDrive(drive, world, params.dt);
            ASSERT_FALSE(stepWorld(world, params).has_value());
        }
    }
}

}  // namespace
}  // namespace motionlab::test
