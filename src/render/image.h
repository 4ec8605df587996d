// RGBA8 images, their PNG encoding (Cairo's PNG writer, which uses libpng) and side-by-side
// composition. Rows are stored top row first.
#ifndef IPVF_RENDER_IMAGE_H_
#define IPVF_RENDER_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace ipvf {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, row-major, top row first
  Image() = default;
  Image(int w, int h, uint8_t value = 255)
      : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, value) {}
  uint8_t* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// PNG file bytes of the image (opaque RGB + alpha as stored).
std::string EncodePng(const Image& image);
// Decodes a PNG (tests and tools); false if the bytes are not a PNG Cairo can read.
bool DecodePng(const std::string& bytes, Image* image);

// The images left to right on a white background, top-aligned.
Image HStack(const std::vector<Image>& images);

// Box filter: each output pixel averages factor x factor input pixels.
Image Downsample(const Image& image, int factor);

// The pixel is "flip red" (the colour of flipped faces in the parameterization pictures):
// red clearly dominates green and blue. No other colour the renderer uses passes this test.
inline bool IsFlipRed(const uint8_t* p) {
  return p[0] >= 90 && p[1] * 10 <= p[0] * 4 && p[2] * 10 <= p[0] * 4;
}

}  // namespace ipvf

#endif  // IPVF_RENDER_IMAGE_H_
