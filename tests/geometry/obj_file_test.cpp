// OBJ files (geometry/obj_file.h): good files of every accepted form, and every malformed one
// refused with its file and line.
// [SECTION] Good files
// [SECTION] Malformed files
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "geometry/obj_file.h"
#include "geometry/shape.h"
#include "support/mesh_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace fs = std::filesystem;

namespace {

constexpr const char* kLabel = "m.obj";

// A unit cube as 6 quads, in two objects, with texture coordinates, normals, a material library
// (which does not exist) and comments.
constexpr const char* kCubeQuads = R"(# a cube
mtllib missing.mtl
o front
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
vt 0 0
vt 1 0
vt 1 1
vn 0 0 1
usemtl nothing
s off
f 1/1 4/2 3/3 2/1
f 5/1/1 6/2/1 7/3/1 8/1/1
g sides
f 1//1 2//1 6//1 5//1
f 2 3 7 6
o back
f 3 4 8 7
f 4 1 5 8
)";

ObjReadResult parse(const std::string& text, double scale = 1.0) {
    return parseObjMesh(text, kLabel, scale);
}

void expectError(const ObjReadResult& r, int line, const std::string& part) {
    ASSERT_FALSE(r.ok()) << "line " << line;
    EXPECT_EQ(r.line, line) << r.error;
    // Built by appending: GCC 12 warns falsely (-Wstringop-overflow) on the concatenation.
    std::string prefix = kLabel;
    if (line > 0) {
        prefix += ':';
        prefix += std::to_string(line);
    }
    prefix += ": ";
    EXPECT_EQ(r.error.rfind(prefix, 0), 0u) << r.error;
    EXPECT_NE(r.error.find(part), std::string::npos) << r.error << "\nexpected: " << part;
}

fs::path tempFolder() {
    const fs::path folder = fs::path(::testing::TempDir()) / "motionlab-obj-test";
    fs::create_directories(folder);
    return folder;
}

}  // namespace

// [SECTION] Good files

TEST(ObjFile, QuadsOfEveryCornerFormAreTriangulatedAndObjectsMerged) {
    const ObjReadResult r = parse(kCubeQuads);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty());
    const TriMesh& cube = *r.mesh;
    EXPECT_EQ(cube.positions.size(), 8u);
    EXPECT_EQ(cube.triangles.size(), 12u);
    EXPECT_EQ(cube.edges.size(), 18u);
    EXPECT_TRUE(closedAndOriented(cube));
    EXPECT_DOUBLE_EQ(signedVolume(cube), 1.0);  // the file's quads are counter-clockwise outside
    EXPECT_DOUBLE_EQ(surfaceArea(cube), 6.0);
    EXPECT_EQ(cube.positions[6], Vec3(1, 1, 1));  // file order kept
}

TEST(ObjFile, ScaleMultipliesEveryPosition) {
    const ObjReadResult r = parse(kCubeQuads, 2.5);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.mesh->positions[6], Vec3(2.5, 2.5, 2.5));
    EXPECT_DOUBLE_EQ(signedVolume(*r.mesh), 2.5 * 2.5 * 2.5);
}

TEST(ObjFile, NegativeIndicesCountBackFromTheLastVertex) {
    const ObjReadResult r = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -1 -3\n");
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.mesh->triangles.size(), 2u);
    const std::array<std::int32_t, 3> first{0, 1, 2}, second{0, 3, 1};
    EXPECT_EQ(r.mesh->triangles[0], first);
    EXPECT_EQ(r.mesh->triangles[1], second);
}

TEST(ObjFile, PolygonsGiveNMinusTwoTrianglesCoveringTheirArea) {
    // A regular hexagon of unit circumradius: area 3 sqrt(3) / 2.
    std::string text;
    for (int k = 0; k < 6; ++k)
        text += "v " + std::to_string(std::cos(k * kPi / 3)) + " " +
                std::to_string(std::sin(k * kPi / 3)) + " 0\n";
    text += "f 1 2 3 4 5 6\n";
    const ObjReadResult r = parse(text);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.mesh->triangles.size(), 4u);
    EXPECT_NEAR(surfaceArea(*r.mesh), 3.0 * std::sqrt(3.0) / 2.0, 1e-5);  // 6-digit input
}

TEST(ObjFile, AcceptsCrlfExtraVertexFieldsLinesPointsAndUnknownStatements) {
    const ObjReadResult r = parse(
        "v 0 0 0 1\r\nv 1 0 0 0.5 0.5 0.5\r\nv 0 1 0\r\nv 5 5 5\r\nl 1 2\r\np 3\r\n"
        "cstype bezier\r\nf 1 2 3 # a comment\r\n");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.mesh->triangles.size(), 1u);
    // The vertex no triangle uses (5 5 5) is left out.
    EXPECT_EQ(r.mesh->positions.size(), 3u);
}

TEST(ObjFile, DropsZeroAreaTrianglesWithOneWarning) {
    const ObjReadResult r =
        parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 3\n");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.mesh->triangles.size(), 1u);
    EXPECT_EQ(r.mesh->positions.size(), 3u);  // vertex 4 was used only by a dropped triangle
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "m.obj: dropped 2 degenerate triangles (zero area) of 3");
}

TEST(ObjFile, ReadsAFileAndAMissingMaterialLibraryIsNoError) {
    const fs::path file = tempFolder() / "cube.obj";
    std::ofstream(file, std::ios::binary) << kCubeQuads;
    const ObjReadResult r = readObjMesh(file, 1.0);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.mesh->triangles.size(), 12u);
}

// [SECTION] Malformed files

TEST(ObjFile, AMissingFileOrAFolderIsAnErrorNamingIt) {
    const fs::path missing = tempFolder() / "nothing-here.obj";
    const ObjReadResult r = readObjMesh(missing);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error, missing.string() + ": no such file (an OBJ mesh)");
    const ObjReadResult folder = readObjMesh(tempFolder());
    ASSERT_FALSE(folder.ok());
    EXPECT_NE(folder.error.find("is a folder"), std::string::npos) << folder.error;
}

TEST(ObjFile, AVertexNeedsThreeFiniteNumbers) {
    expectError(parse("v 0 0 0\nv 1 2\n"), 2, "a vertex needs three numbers x y z, found 2");
    expectError(parse("# c\n\nv 0 zero 0\n"), 3,
                "a vertex's y must be a finite number, found \"zero\"");
    expectError(parse("v 0 0 nan\n"), 1, "a vertex's z must be a finite number");
    expectError(parse("v 1e999 0 0\n"), 1, "a vertex's x must be a finite number");
    expectError(parse("v 0 0 0x1\n"), 1, "found \"0x1\"");
}

TEST(ObjFile, AFaceNeedsThreeCornersWithValidIndices) {
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expectError(parse(three + "f 1 2\n"), 4, "a face needs at least three corners, found 2");
    expectError(parse(three + "f 1 2 4\n"), 4,
                "corner 3: vertex index 4 is out of range: the file has 3 vertices");
    expectError(parse(three + "f 1 0 2\n"), 4, "corner 2: vertex index 0: OBJ indices start at 1");
    expectError(parse(three + "f -4 -2 -1\n"), 4,
                "corner 1: vertex index -4 is out of range: only 3 vertices are defined before");
    expectError(parse(three + "f 1 2 x\n"), 4,
                "corner 3: expected an integer vertex index, found \"x\"");
    expectError(parse(three + "f 1 2 3.5\n"), 4, "found \"3.5\"");
    expectError(parse(three + "f 1/1 2 3\n"), 4,
                "corner 1: texture coordinate index 1 is out of range: the file has 0 texture "
                "coordinates");
    expectError(parse(three + "vn 0 0 1\nf 1//2 2 3\n"), 5, "normal index 2 is out of range");
    expectError(parse(three + "f 1/1/1/1 2 3\n"), 4, "expected a corner v, v/vt, v//vn or v/vt/vn");
    // A negative index counts only the vertices above the face.
    expectError(parse("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n"), 3,
                "vertex index -3 is out of range: only 2 vertices are defined before this line");
}

TEST(ObjFile, AFileWithoutTrianglesIsAnError) {
    expectError(parse(""), 0, "no triangles");
    expectError(parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n"), 0,
                "no triangles: the file has no face (\"f\") lines");
    expectError(parse("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), 0,
                "every one of the file's 1 triangles has zero area");
}

TEST(ObjFile, ReadingAMalformedFileNamesItsPathAndLine) {
    const fs::path file = tempFolder() / "bad.obj";
    std::ofstream(file, std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1\n";
    const ObjReadResult r = readObjMesh(file);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.line, 3);
    EXPECT_EQ(r.error.rfind(file.string() + ":3: a vertex needs three numbers", 0), 0u) << r.error;
}

// Thousands of random edits of a good file: each either reads as a valid mesh (every index in
// range, every position finite, no zero-area triangle) or fails with a message naming the file.
TEST(ObjFile, RandomlyEditedFilesGiveAValidMeshOrANamedError) {
    Random random(2024);
    const std::string alphabet = " /-+0123456789.eE\nvfto#\t\r";
    int good = 0, bad = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = kCubeQuads;
        const int edits = 1 + static_cast<int>(random.uniform(0, 4));
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = static_cast<std::size_t>(random.uniform(0, text.size()));
            const char c = alphabet[static_cast<std::size_t>(random.uniform(0, alphabet.size()))];
            switch (static_cast<int>(random.uniform(0, 3))) {
                case 0:
                    text.erase(at, 1);
                    break;
                case 1:
                    text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c);
                    break;
                default:
                    if (at < text.size()) text[at] = c;
                    break;
            }
        }
        const ObjReadResult r = parse(text);
        if (!r.ok()) {
            ++bad;
            EXPECT_EQ(r.error.rfind("m.obj", 0), 0u) << r.error;
            continue;
        }
        ++good;
        const TriMesh& mesh = *r.mesh;
        ASSERT_FALSE(mesh.triangles.empty());
        for (const Vec3& p : mesh.positions)
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << text;
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            for (const std::int32_t v : mesh.triangles[i])
                ASSERT_TRUE(v >= 0 && static_cast<std::size_t>(v) < mesh.positions.size()) << text;
            EXPECT_GT(triangleArea(mesh, i), 0.0) << text;
        }
    }
    // Both outcomes occur: the edits are neither all harmless nor all fatal.
    EXPECT_GT(good, 100);
    EXPECT_GT(bad, 100);
}

// The shipped bunny (scripts/make-meshes.py): nine closed parts, each turned outward.
TEST(ObjFile, TheShippedBunnyIsNineClosedOutwardShellsAboutOneAndAHalfLong) {
    const fs::path file = fs::path(MOTIONLAB_SOURCE_DIR) / "presets" / "meshes" / "bunny.obj";
    const ObjReadResult r = readObjMesh(file);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty());
    const TriMesh& bunny = *r.mesh;
    EXPECT_GE(bunny.triangles.size(), 300u);
    EXPECT_LE(bunny.triangles.size(), 2000u);
    EXPECT_TRUE(closedAndOriented(bunny));
    EXPECT_EQ(eulerCharacteristic(bunny), 2 * 9);  // nine spheres
    EXPECT_GT(signedVolume(bunny), 0.0);
    const Box3 box = bounds(bunny);
    EXPECT_NEAR(box.hi.z - box.lo.z, 1.5, 0.1);           // nose to tail along Z
    EXPECT_GT(box.hi.y - box.lo.y, box.hi.x - box.lo.x);  // taller than wide (the ears)
    EXPECT_NEAR(box.hi.z + box.lo.z, 0.0, 1e-6);          // centred
}

TEST(ObjText, ReadsBackToTheSamePositionsAndTriangles) {
    TriMesh mesh = makeIcosphere(0.7, 2);
    mesh.positions[3] = Vec3(0.1, 1.0 / 3.0, -1e-17);  // digits that a fixed format would lose
    const std::string text = objText(mesh, "a sphere\nsecond line");
    EXPECT_EQ(text.rfind("# a sphere\n# second line\nv ", 0), 0u);
    const ObjReadResult read = parseObjMesh(text, "sphere.obj");
    ASSERT_TRUE(read.ok()) << read.error;
    ASSERT_EQ(read.mesh->positions.size(), mesh.positions.size());
    // tinyobjloader parses to within a few ulps; strtod, correctly rounded, reads back exactly.
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (int axis = 0; axis < 3; ++axis)
            EXPECT_NEAR(read.mesh->positions[i][axis], mesh.positions[i][axis], 1e-15) << i;
    EXPECT_EQ(read.mesh->triangles, mesh.triangles);
    std::size_t at = text.find("\nv ");
    for (const Vec3& p : mesh.positions) {
        char* end = nullptr;
        const char* s = text.c_str() + at + 3;
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_EQ(std::strtod(s, &end), p[axis]);
            s = end;
        }
        at = text.find('\n', at + 1);
    }
}
