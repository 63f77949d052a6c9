// Shared helpers of the export tests: the shipped presets and their meshes, glTF parsed back with
// tinygltf, accessors read back as floats with their bounds checked, and glTF's own LINEAR
// interpolation of a channel (lerp, short-arc slerp), written here from the specification.
#pragma once

#include <gtest/gtest.h>

// The same configuration as core/export/gltf.cpp, whose implementation the tests link.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "export/export.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"

namespace motionlab::test {

inline std::filesystem::path shippedPreset(const std::string& name) {
    return std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets" / name;
}

inline Preset loadShipped(const std::string& name) {
    PresetLoadResult loaded = loadPreset(shippedPreset(name));
    EXPECT_TRUE(loaded.ok()) << name << ": " << (loaded.error ? loaded.error->message : "");
    return loaded.ok() ? *loaded.preset : Preset{};
}

inline SceneMeshes meshesOf(const Preset& preset) {
    SceneMeshesResult built =
        buildSceneMeshes(preset, std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets", "test");
    EXPECT_TRUE(built.ok());
    return built.ok() ? *built.meshes : SceneMeshes{};
}

// The glTF (or GLB) bytes parsed by tinygltf; fails the test when they do not parse.
inline tinygltf::Model parseGltf(const std::string& bytes, bool binary) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    const bool ok =
        binary ? loader.LoadBinaryFromMemory(&model, &error, &warning,
                                             reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()))
               : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                            static_cast<unsigned int>(bytes.size()), "");
    EXPECT_TRUE(ok) << error;
    EXPECT_TRUE(warning.empty()) << warning;
    return model;
}

inline int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;
    }
}

inline std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return 4;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        default:
            return 0;
    }
}

// Accessor index's values as doubles (floats and unsigned integers), after checking that it lies
// inside its bufferView and the view inside its buffer.
inline std::vector<double> readAccessor(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& accessor = model.accessors.at(static_cast<std::size_t>(index));
    const tinygltf::BufferView& view =
        model.bufferViews.at(static_cast<std::size_t>(accessor.bufferView));
    const tinygltf::Buffer& buffer = model.buffers.at(static_cast<std::size_t>(view.buffer));
    const std::size_t size = componentSize(accessor.componentType);
    const auto n = static_cast<std::size_t>(componentCount(accessor.type));
    EXPECT_GT(size, 0u);
    EXPECT_GT(n, 0u);
    EXPECT_EQ(accessor.byteOffset % 4, 0u);
    EXPECT_EQ(view.byteOffset % 4, 0u);
    EXPECT_EQ(view.byteStride, 0u);
    EXPECT_LE(view.byteOffset + view.byteLength, buffer.data.size());
    EXPECT_LE(accessor.byteOffset + accessor.count * n * size, view.byteLength);
    std::vector<double> values(accessor.count * n);
    if (view.byteOffset + view.byteLength > buffer.data.size() ||
        accessor.byteOffset + accessor.count * n * size > view.byteLength)
        return {};
    const unsigned char* at = buffer.data.data() + view.byteOffset + accessor.byteOffset;
    for (std::size_t i = 0; i < values.size(); ++i, at += size) {
        if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            float f;
            std::memcpy(&f, at, 4);
            values[i] = f;
        } else if (size == 4) {
            std::uint32_t v;
            std::memcpy(&v, at, 4);
            values[i] = v;
        } else {
            std::uint16_t v;
            std::memcpy(&v, at, 2);
            values[i] = v;
        }
    }
    return values;
}

inline int nodeNamed(const tinygltf::Model& model, const std::string& name) {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
        if (model.nodes[i].name == name) return static_cast<int>(i);
    return -1;
}

// A node's static translation and rotation, glTF's defaults when it gives none.
inline Vec3 translationOf(const tinygltf::Node& node) {
    const std::vector<double>& t = node.translation;
    return t.empty() ? Vec3(0.0) : Vec3(t.at(0), t.at(1), t.at(2));
}
inline std::vector<double> rotationOf(const tinygltf::Node& node) {
    return node.rotation.empty() ? std::vector<double>{0, 0, 0, 1} : node.rotation;
}

// The sampler of animation's channel that targets (node, path), or nullptr.
inline const tinygltf::AnimationSampler* samplerOf(const tinygltf::Animation& animation, int node,
                                                   const std::string& path) {
    for (const tinygltf::AnimationChannel& channel : animation.channels)
        if (channel.target_node == node && channel.target_path == path)
            return &animation.samplers.at(static_cast<std::size_t>(channel.sampler));
    return nullptr;
}

// glTF LINEAR interpolation of n-component keys (input times, output values) at time t:
// clamped outside the keys; translations lerp, rotations (n == 4) slerp the short arc.
inline std::vector<double> interpolate(const std::vector<double>& input,
                                       const std::vector<double>& output, int n, double t) {
    const auto size = static_cast<std::size_t>(n);
    std::size_t k = 0;
    while (k + 1 < input.size() && input[k + 1] <= t)
        ++k;
    std::vector<double> a(output.begin() + static_cast<long>(k * size),
                          output.begin() + static_cast<long>((k + 1) * size));
    if (k + 1 >= input.size() || t <= input[k]) return a;
    const std::vector<double> b(output.begin() + static_cast<long>((k + 1) * size),
                                output.begin() + static_cast<long>((k + 2) * size));
    const double s = (t - input[k]) / (input[k + 1] - input[k]);
    std::vector<double> r(size);
    if (n != 4) {
        for (std::size_t c = 0; c < size; ++c)
            r[c] = (1 - s) * a[c] + s * b[c];
        return r;
    }
    double dot = 0.0;
    for (std::size_t c = 0; c < 4; ++c)
        dot += a[c] * b[c];
    const double sign = dot < 0 ? -1.0 : 1.0;
    const double theta = std::acos(std::min(1.0, std::abs(dot)));
    const double wa = theta < 1e-9 ? 1 - s : std::sin((1 - s) * theta) / std::sin(theta);
    const double wb = theta < 1e-9 ? s : std::sin(s * theta) / std::sin(theta);
    for (std::size_t c = 0; c < 4; ++c)
        r[c] = wa * a[c] + sign * wb * b[c];
    return r;
}

// The distance between two rotations given as [x, y, z, w] and a Quat, up to sign.
inline double rotationGap(const std::vector<double>& xyzw, const Quat& q) {
    const double plus = std::abs(xyzw[0] - q.x) + std::abs(xyzw[1] - q.y) +
                        std::abs(xyzw[2] - q.z) + std::abs(xyzw[3] - q.w);
    const double minus = std::abs(xyzw[0] + q.x) + std::abs(xyzw[1] + q.y) +
                         std::abs(xyzw[2] + q.z) + std::abs(xyzw[3] + q.w);
    return std::min(plus, minus);
}

// The rules every accessor of an export keeps: inside its view and buffer, 4-byte aligned, vertex
// and index views tight, min/max (where given) the data's own, indices within their vertices,
// sampler inputs strictly increasing, consecutive rotations on one hemisphere.
inline void expectConsistentAccessors(const tinygltf::Model& model) {
    ASSERT_EQ(model.buffers.size(), 1u);
    EXPECT_EQ(model.buffers[0].data.size() % 4, 0u);
    for (std::size_t i = 0; i < model.accessors.size(); ++i) {
        const tinygltf::Accessor& accessor = model.accessors[i];
        const std::vector<double> values = readAccessor(model, static_cast<int>(i));
        ASSERT_EQ(values.size(),
                  accessor.count * static_cast<std::size_t>(componentCount(accessor.type)));
        const tinygltf::BufferView& view =
            model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
        if (view.target != 0) {  // vertex and index views hold one accessor, tightly
            EXPECT_EQ(view.byteLength, accessor.count * componentSize(accessor.componentType) *
                                           static_cast<std::size_t>(componentCount(accessor.type)));
        }
        if (accessor.minValues.empty()) continue;
        const auto n = static_cast<std::size_t>(componentCount(accessor.type));
        ASSERT_EQ(accessor.minValues.size(), n);
        ASSERT_EQ(accessor.maxValues.size(), n);
        for (std::size_t c = 0; c < n; ++c) {
            double lo = values[c], hi = values[c];
            for (std::size_t k = c; k < values.size(); k += n) {
                lo = std::min(lo, values[k]);
                hi = std::max(hi, values[k]);
            }
            EXPECT_EQ(accessor.minValues[c], lo);
            EXPECT_EQ(accessor.maxValues[c], hi);
        }
    }
    // Every primitive's POSITION has bounds and its indices address its vertices; index
    // views are ELEMENT_ARRAY_BUFFER, vertex views ARRAY_BUFFER.
    for (const tinygltf::Mesh& mesh : model.meshes)
        for (const tinygltf::Primitive& primitive : mesh.primitives) {
            const int position = primitive.attributes.at("POSITION");
            const tinygltf::Accessor& p = model.accessors[static_cast<std::size_t>(position)];
            EXPECT_EQ(p.minValues.size(), 3u);
            EXPECT_EQ(model.bufferViews[static_cast<std::size_t>(p.bufferView)].target,
                      TINYGLTF_TARGET_ARRAY_BUFFER);
            const tinygltf::Accessor& ix =
                model.accessors[static_cast<std::size_t>(primitive.indices)];
            EXPECT_EQ(model.bufferViews[static_cast<std::size_t>(ix.bufferView)].target,
                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            EXPECT_EQ(ix.count % 3, 0u);
            for (double index : readAccessor(model, primitive.indices))
                EXPECT_LT(index, static_cast<double>(p.count));
            EXPECT_GE(primitive.material, 0);
        }
    // The sampler input strictly increases; consecutive rotations are on one hemisphere.
    for (const tinygltf::Animation& animation : model.animations)
        for (const tinygltf::AnimationChannel& channel : animation.channels) {
            const auto& sampler = animation.samplers[static_cast<std::size_t>(channel.sampler)];
            const std::vector<double> input = readAccessor(model, sampler.input);
            for (std::size_t k = 1; k < input.size(); ++k)
                EXPECT_GT(input[k], input[k - 1]);
            if (channel.target_path != "rotation") continue;
            const std::vector<double> q = readAccessor(model, sampler.output);
            for (std::size_t k = 4; k < q.size(); k += 4) {
                double dot = 0.0;
                for (std::size_t c = 0; c < 4; ++c)
                    dot += q[k + c] * q[k - 4 + c];
                EXPECT_GE(dot, 0.0) << k / 4;
            }
        }
}

}  // namespace motionlab::test
