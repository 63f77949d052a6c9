// [SECTION] The line-by-line check
// [SECTION] parseObjMesh, readObjMesh
#include "geometry/obj_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <new>
#include <system_error>
#include <type_traits>
#include <utility>

#include <tiny_obj_loader.h>

#include "text/format.h"

namespace motionlab {

static_assert(
    std::is_same_v<tinyobj::real_t, double>,
    "the geometry library reads OBJ files in double precision (TINYOBJLOADER_USE_DOUBLE)");

namespace {

// [SECTION] The line-by-line check

// A failure of the check: the 1-based line and what is wrong there.
struct LineError {
    int line = 0;
    std::string message;
};

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// The whitespace-separated tokens of one line, up to a comment. Fills tokens in place.
void splitTokens(std::string_view line, std::vector<std::string_view>& tokens) {
    tokens.clear();
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i]))
            ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
    }
}

std::optional<double> parseDouble(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);  // from_chars refuses '+'
    double v = 0.0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return v;
}

std::optional<long long> parseIndex(std::string_view token) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    long long v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return v;
}

// How many v, vt and vn statements the text holds: positive indices may name any of them.
struct ElementCounts {
    long long v = 0, vt = 0, vn = 0;
};

template <class Visit>
void forEachLine(std::string_view text, Visit&& visit) {
    int number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++number;
        if (!visit(number, text.substr(start, end - start))) return;
        start = end + 1;
    }
}

ElementCounts countElements(std::string_view text) {
    ElementCounts counts;
    std::vector<std::string_view> tokens;
    forEachLine(text, [&](int, std::string_view line) {
        splitTokens(line, tokens);
        if (tokens.empty()) return true;
        if (tokens[0] == "v") ++counts.v;
        if (tokens[0] == "vt") ++counts.vt;
        if (tokens[0] == "vn") ++counts.vn;
        return true;
    });
    return counts;
}

// "1 vertex", "3 vertices", "2 normals".
std::string countText(long long n, std::string_view what) {
    std::string text = std::to_string(n);
    text += ' ';
    text += what;
    if (n != 1) {
        if (what == "vertex")
            text.replace(text.size() - 2, 2, "ices");
        else
            text += 's';
    }
    return text;
}

// One index of a face corner: what it names ("vertex"), how many the file has (total) and how
// many are defined before this line (sofar, for a negative index).
std::optional<std::string> checkIndex(std::string_view token, const char* what, long long total,
                                      long long sofar) {
    const std::optional<long long> index = parseIndex(token);
    if (!index)
        return std::string("expected an integer ") + what + " index, found " +
               text::quoteForMessage(token);
    if (*index == 0) return std::string(what) + " index 0: OBJ indices start at 1";
    if (*index > 0 && *index > total)
        return std::string(what) + " index " + std::to_string(*index) +
               " is out of range: the file has " + countText(total, what);
    if (*index < 0 && -*index > sofar)
        return std::string(what) + " index " + std::to_string(*index) + " is out of range: only " +
               countText(sofar, what) + (sofar == 1 ? " is" : " are") + " defined before this line";
    return std::nullopt;
}

// The corner "v", "v/vt", "v//vn" or "v/vt/vn".
std::optional<std::string> checkCorner(std::string_view corner, const ElementCounts& total,
                                       const ElementCounts& sofar) {
    std::string_view parts[3];
    int count = 0;
    std::size_t start = 0;
    while (true) {
        const std::size_t slash = corner.find('/', start);
        if (count == 3)
            return "expected a corner v, v/vt, v//vn or v/vt/vn, found " +
                   text::quoteForMessage(corner);
        parts[count++] =
            corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    if (auto e = checkIndex(parts[0], "vertex", total.v, sofar.v)) return e;
    if (count > 1 && !parts[1].empty())
        if (auto e = checkIndex(parts[1], "texture coordinate", total.vt, sofar.vt)) return e;
    if (count > 2 && !parts[2].empty())
        if (auto e = checkIndex(parts[2], "normal", total.vn, sofar.vn)) return e;
    return std::nullopt;
}

// The first malformed line, or none; faces counts the f statements.
std::optional<LineError> checkLines(std::string_view text, long long& faces) {
    const ElementCounts total = countElements(text);
    ElementCounts sofar;
    std::optional<LineError> error;
    std::vector<std::string_view> tokens;
    faces = 0;
    forEachLine(text, [&](int number, std::string_view line) {
        splitTokens(line, tokens);
        if (tokens.empty()) return true;
        const std::string_view keyword = tokens[0];
        if (keyword == "v") {
            if (tokens.size() < 4) {
                error = LineError{number, "a vertex needs three numbers x y z, found " +
                                              std::to_string(tokens.size() - 1)};
                return false;
            }
            for (std::size_t k = 1; k <= 3; ++k) {
                const std::optional<double> c = parseDouble(tokens[k]);
                if (!c || !std::isfinite(*c)) {
                    error = LineError{number, std::string("a vertex's ") + "xyz"[k - 1] +
                                                  " must be a finite number, found " +
                                                  text::quoteForMessage(tokens[k])};
                    return false;
                }
            }
            ++sofar.v;
        } else if (keyword == "vt") {
            ++sofar.vt;
        } else if (keyword == "vn") {
            ++sofar.vn;
        } else if (keyword == "f") {
            if (tokens.size() < 4) {
                error = LineError{number, "a face needs at least three corners, found " +
                                              std::to_string(tokens.size() - 1)};
                return false;
            }
            for (std::size_t k = 1; k < tokens.size(); ++k) {
                if (auto e = checkCorner(tokens[k], total, sofar)) {
                    error = LineError{number, "corner " + std::to_string(k) + ": " + *e};
                    return false;
                }
            }
            ++faces;
        }
        return true;
    });
    return error;
}

// [SECTION] parseObjMesh, readObjMesh

ObjReadResult failure(const std::string& label, int line, const std::string& message) {
    ObjReadResult result;
    result.line = line;
    result.error = label + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
    return result;
}

ObjReadResult parseChecked(std::string_view text, const std::string& label, double scale) {
    long long faces = 0;
    if (const std::optional<LineError> error = checkLines(text, faces))
        return failure(label, error->line, error->message);
    if (faces == 0) return failure(label, 0, "no triangles: the file has no face (\"f\") lines");

    // tinyobjloader reads a comment after a statement ("f 1 2 3 # top") as part of it: it is
    // given the text without comments.
    std::string uncommented;
    uncommented.reserve(text.size());
    forEachLine(text, [&](int, std::string_view line) {
        uncommented += line.substr(0, line.find('#'));
        uncommented += '\n';
        return true;
    });
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // Parsed from the text: the mtllib statements are ignored, so materials are never read.
    if (!reader.ParseFromString(uncommented, std::string(), config))
        return failure(label, 0, "tinyobjloader: " + reader.Error());
    const std::vector<double>& v = reader.GetAttrib().vertices;
    const std::size_t vertexCount = v.size() / 3;

    // Every shape's triangles, merged; the vertices they use, renumbered in file order.
    std::vector<std::int32_t> renumbered(vertexCount, -1);
    std::vector<std::array<std::int32_t, 3>> corners;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
        std::size_t offset = 0;
        for (const unsigned int n : shape.mesh.num_face_vertices) {
            if (n != 3 || offset + 3 > indices.size())
                return failure(label, 0,
                               "tinyobjloader left a face of " + std::to_string(n) +
                                   " corners untriangulated");
            std::array<std::int32_t, 3> t{};
            for (int k = 0; k < 3; ++k) {
                const int index = indices[offset + k].vertex_index;
                if (index < 0 || static_cast<std::size_t>(index) >= vertexCount)
                    return failure(label, 0, "tinyobjloader produced a vertex index out of range");
                t[k] = index;
            }
            corners.push_back(t);
            offset += 3;
        }
    }
    TriMesh mesh;
    std::size_t degenerate = 0;
    const auto position = [&](std::int32_t i) {
        return scale * Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    };
    for (const std::array<std::int32_t, 3>& t : corners) {
        const Vec3 a = position(t[0]), b = position(t[1]), c = position(t[2]);
        if (glm::cross(b - a, c - a) == Vec3(0.0)) {
            ++degenerate;
            continue;
        }
        mesh.triangles.push_back(t);
        for (const std::int32_t i : t)
            renumbered[i] = 0;
    }
    if (mesh.triangles.empty())
        return failure(label, 0,
                       "no triangles: every one of the file's " + std::to_string(corners.size()) +
                           " triangles has zero area");
    for (std::size_t i = 0; i < vertexCount; ++i) {
        if (renumbered[i] < 0) continue;
        renumbered[i] = static_cast<std::int32_t>(mesh.positions.size());
        mesh.positions.push_back(position(static_cast<std::int32_t>(i)));
    }
    for (std::array<std::int32_t, 3>& t : mesh.triangles)
        for (std::int32_t& i : t)
            i = renumbered[i];
    mesh.deriveEdges();

    ObjReadResult result;
    if (degenerate > 0)
        result.warnings.push_back(label + ": dropped " + std::to_string(degenerate) +
                                  " degenerate triangle" + (degenerate == 1 ? "" : "s") +
                                  " (zero area) of " + std::to_string(corners.size()));
    result.mesh = std::move(mesh);
    return result;
}

}  // namespace

ObjReadResult parseObjMesh(std::string_view text, const std::string& label, double scale) {
    try {
        return parseChecked(text, label, scale);
    } catch (const std::bad_alloc&) {
        return failure(label, 0, "out of memory while reading the OBJ file");
    } catch (...) {
        return failure(label, 0, "internal error while reading the OBJ file");
    }
}

ObjReadResult readObjMesh(const std::filesystem::path& file, double scale) {
    const std::string label = file.string();
    try {
        std::error_code ec;
        const std::filesystem::file_status status = std::filesystem::status(file, ec);
        if (!std::filesystem::exists(status))
            return failure(label, 0, "no such file (an OBJ mesh)");
        if (std::filesystem::is_directory(status))
            return failure(label, 0, "is a folder, not an OBJ file");
        const std::uintmax_t size = std::filesystem::file_size(file, ec);
        if (!ec && size > kMaxObjFileBytes)
            return failure(label, 0,
                           "the file is " + std::to_string(size) + " bytes; OBJ files of at most " +
                               std::to_string(kMaxObjFileBytes) + " bytes are read");
        std::ifstream in(file, std::ios::binary);
        if (!in) return failure(label, 0, "cannot open the file for reading");
        std::string text;
        text.reserve(ec ? 0 : static_cast<std::size_t>(size));
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (in.bad()) return failure(label, 0, "cannot read the file");
        if (text.size() > kMaxObjFileBytes)
            return failure(
                label, 0, "the file is larger than " + std::to_string(kMaxObjFileBytes) + " bytes");
        return parseChecked(text, label, scale);
    } catch (const std::bad_alloc&) {
        return failure(label, 0, "out of memory while reading the OBJ file");
    } catch (...) {
        return failure(label, 0, "internal error while reading the OBJ file");
    }
}

std::string objText(const TriMesh& mesh, std::string_view comment) {
    std::string out;
    out.reserve(40 * mesh.positions.size() + 24 * mesh.triangles.size() + comment.size() + 16);
    while (!comment.empty()) {
        const std::size_t end = comment.find('\n');
        out += "# ";
        out += comment.substr(0, end);
        out += '\n';
        comment = end == std::string_view::npos ? std::string_view{} : comment.substr(end + 1);
    }
    for (const Vec3& p : mesh.positions) {
        out += 'v';
        for (int axis = 0; axis < 3; ++axis) {
            out += ' ';
            text::appendNumber(out, p[axis]);
        }
        out += '\n';
    }
    for (const auto& t : mesh.triangles) {
        out += 'f';
        for (const std::int32_t index : t) {
            out += ' ';
            out += std::to_string(index + 1);
        }
        out += '\n';
    }
    return out;
}

}  // namespace motionlab
