// libFuzzer target of the preset reader: parsePreset on any bytes, under ASan and UBSan (the
// "fuzz" preset, clang only; scripts/fuzz runs it, scripts/test briefly). Beyond "no crash, no
// undefined behaviour, no leak" it checks what parsePreset promises: a preset or an error, never
// both; every diagnostic names the file; at most 100 warnings and the count of the rest; a
// loaded preset passes validate() and what serializePreset writes of it loads again.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "preset/preset.h"

namespace {

constexpr const char* kLabel = "fuzz.json";

[[noreturn]] void broken(const char* promise, const std::string& detail) {
    std::fprintf(stderr, "preset_fuzzer: %s: %s\n", promise, detail.c_str());
    std::abort();
}

void check(const motionlab::PresetLoadResult& result, const char* what) {
    using motionlab::PresetDiagnostic;
    if (result.ok() == result.error.has_value())
        broken("a preset or an error, never both nor neither", what);
    if (result.error && result.error->file != kLabel)
        broken("an error names the file", result.error->toString());
    if (result.warnings.size() > 101) broken("at most 101 warnings", what);
    for (const PresetDiagnostic& warning : result.warnings)
        if (warning.file != kLabel) broken("a warning names the file", warning.toString());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const motionlab::PresetLoadResult result = motionlab::parsePreset(text, kLabel);
    check(result, "the input");
    if (!result.ok()) return 0;
    if (const auto error = motionlab::validate(*result.preset, kLabel))
        broken("a loaded preset passes validate()", error->toString());
    const std::string written = motionlab::serializePreset(*result.preset);
    const motionlab::PresetLoadResult again = motionlab::parsePreset(written, kLabel);
    check(again, "the preset as written");
    if (!again.ok()) broken("a loaded preset, written, loads again", again.error->toString());
    return 0;
}
