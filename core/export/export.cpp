// A stub until the export is written: every call fails with a clear error.
#include "export/export.h"

namespace motionlab {

std::optional<ExportFormat> exportFormatFromPath(const std::filesystem::path&) {
    return std::nullopt;
}

std::optional<FieldError> validate(const ExportSettings&) {
    return std::nullopt;
}

ExportResult buildExport(const Preset&, const SceneMeshes*, ExportFormat, const ExportSettings&,
                         const std::string&, const ExportProgress&) {
    ExportResult result;
    result.error = "export is not implemented yet";
    return result;
}

ExportResult exportToFile(const Preset&, const SceneMeshes*, const std::filesystem::path&,
                          const ExportSettings&, const std::string&, const ExportProgress&) {
    ExportResult result;
    result.error = "export is not implemented yet";
    return result;
}

}  // namespace motionlab
