// Wavefront OBJ files as triangle meshes (docs/presets.md, "OBJ files"): a line-by-line check
// that names the line of every malformed statement, then tinyobjloader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/mesh.h"

namespace motionlab {

// A file larger than this is refused before it is read.
inline constexpr std::uintmax_t kMaxObjFileBytes = 256u << 20;  // 256 MiB

struct ObjReadResult {
    std::optional<TriMesh> mesh;        // set on success
    std::string error;                  // "<file>:<line>: what is wrong", or "<file>: ..."
    int line = 0;                       // the error's 1-based line; 0 for the whole file
    std::vector<std::string> warnings;  // "<file>: dropped 3 degenerate triangles ..."
    bool ok() const { return mesh.has_value(); }
};

// The OBJ text as one mesh: every object and group of the file merged, polygons triangulated,
// positions multiplied by scale. label names the file in messages.
//
// Accepted: v (x y z, optionally w or a colour after them), vt, vn, f with v, v/vt, v//vn or
// v/vt/vn corners, positive (1-based) and negative (relative) indices, o, g, s, usemtl, mtllib
// (materials are not read, so a missing .mtl is no error), l, p, comments, CRLF line ends and
// any other statement, which is ignored. Errors, each with its line: a v without three finite
// numbers; an f with fewer than three corners, or a corner whose index is not an integer, is 0,
// or names no vertex (texture coordinate, normal) of the file: a positive index beyond the
// file's count, a negative one before the first defined on an earlier line. A file with no
// triangle is an error. Polygons are triangulated by tinyobjloader (a quad along its shorter
// diagonal). Vertices that no triangle uses are left out (the others keep their file order);
// triangles of exactly zero area (a repeated corner, three collinear corners) are dropped with
// one warning that counts them. Never throws.
ObjReadResult parseObjMesh(std::string_view text, const std::string& label, double scale = 1.0);

// Reads file and parses it as parseObjMesh, the path naming it in messages. A missing or
// unreadable file, or one larger than kMaxObjFileBytes, is an error. Never throws.
ObjReadResult readObjMesh(const std::filesystem::path& file, double scale = 1.0);

// The mesh as OBJ text: the comment lines ("# " before each line of comment, none when empty),
// then one "v x y z" per position (each coordinate in the shortest form that reads back exactly)
// and one "f a b c" per triangle (1-based). parseObjMesh reads it back to the same triangles (when
// every vertex is used) and positions within a few ulps (tinyobjloader's number parser is not
// correctly rounded; strtod reads every coordinate back exactly). Write it with
// replaceFileAtomically (preset/atomic_file.h).
std::string objText(const TriMesh& mesh, std::string_view comment = {});

}  // namespace motionlab
