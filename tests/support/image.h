// PNG images for end-to-end tests that check screenshots: loading and reading pixels.
#pragma once

#include <stb_image.h>

#include <cstddef>
#include <filesystem>
#include <vector>

namespace motionlab::test {

// RGBA8, top row first; empty (0 x 0) when the file could not be read.
struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;

    const unsigned char* at(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)) *
                     4];
    }
};

inline Image readPng(const std::filesystem::path& file) {
    Image image;
    int channels = 0;
    unsigned char* data = stbi_load(file.c_str(), &image.width, &image.height, &channels, 4);
    if (data) {
        image.rgba.assign(data, data + static_cast<std::size_t>(image.width) *
                                           static_cast<std::size_t>(image.height) * 4);
        stbi_image_free(data);
    }
    return image;
}

inline double luminance(const unsigned char* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

}  // namespace motionlab::test
