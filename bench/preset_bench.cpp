// Reading presets of hostile shapes (issue 11): each is generated to 1, 8 and 64 MiB (the
// loader's size limit) and parsed by parsePreset. The time per byte must not grow with the size.
// The shapes: deep nesting cut short (a syntax error at the bottom), deep nesting closed in an
// unknown field, one object of distinct unknown keys, one known key repeated, a long array, a
// long string, and many key poses.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "preset/preset.h"

using namespace motionlab;

namespace {

constexpr const char* kHeader = R"({"format": "motionlab-preset", "version": 1, )";
constexpr const char* kMotion =
    R"("motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},)"
    R"( {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]})";

enum Shape : int { DeepCut, DeepClosed, WideKeys, RepeatedKey, LongArray, LongString, KeyPoses };
const char* const kShapeNames[] = {"deep nesting, cut short",
                                   "deep nesting, closed",
                                   "distinct unknown keys",
                                   "one key repeated",
                                   "long array",
                                   "long string",
                                   "key poses"};

// A preset of the shape, of about bytes bytes.
std::string hostile(Shape shape, std::size_t bytes) {
    std::string text;
    text.reserve(bytes + 256);
    switch (shape) {
        case DeepCut:
            text.assign(bytes, '[');
            break;
        case DeepClosed:
            text = std::string(kHeader) + kMotion + R"(, "deep": )";
            text.append(bytes / 2, '[');
            text.append(bytes / 2, ']');
            text += '}';
            break;
        case WideKeys:
            text = std::string(kHeader) + kMotion;
            for (std::size_t i = 0; text.size() < bytes; ++i)
                text += ", \"k" + std::to_string(i) + "\": 0";
            text += '}';
            break;
        case RepeatedKey:
            text = std::string(kHeader) + kMotion;
            while (text.size() < bytes)
                text += R"(, "name": "x")";
            text += '}';
            break;
        case LongArray:
            text = std::string(kHeader) + kMotion + R"(, "numbers": [0)";
            while (text.size() < bytes)
                text += ", 1.5";
            text += "]}";
            break;
        case LongString:
            text = std::string(kHeader) + kMotion + R"(, "name": ")";
            text.append(bytes, 'a');
            text += "\"}";
            break;
        case KeyPoses:
            text = std::string(kHeader) +
                   R"("motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]})";
            for (std::size_t i = 1; text.size() < bytes; ++i)
                text += R"(, {"position": [)" + std::to_string(i % 1000) +
                        R"(, 0, 0], "rotation": [0, 0, 0.6, 0.8]})";
            text += "]}}";
            break;
    }
    return text;
}

void BM_ParseHostilePreset(benchmark::State& state) {
    const auto shape = static_cast<Shape>(state.range(0));
    const std::string text = hostile(shape, static_cast<std::size_t>(state.range(1)) << 20);
    bool ok = false;
    for (auto _ : state) {
        const PresetLoadResult result = parsePreset(text, "bench.json");
        ok = result.ok();
        benchmark::DoNotOptimize(result);
    }
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
    state.SetLabel(std::string(kShapeNames[shape]) + (ok ? ", loads" : ", fails"));
}
BENCHMARK(BM_ParseHostilePreset)
    ->ArgsProduct({{DeepCut, DeepClosed, WideKeys, RepeatedKey, LongArray, LongString, KeyPoses},
                   {1, 8, 64}})
    ->ArgNames({"shape", "MiB"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
