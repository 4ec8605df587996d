#include "render/image.h"

#include <algorithm>
#include <cstring>

#include "render/cairo_image.h"

namespace ipvf {
namespace {

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct ReadState {
  const std::string* bytes;
  size_t offset;
};

cairo_status_t ReadFromString(void* closure, unsigned char* data, unsigned int length) {
  auto* s = static_cast<ReadState*>(closure);
  if (s->offset + length > s->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, s->bytes->data() + s->offset, length);
  s->offset += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

cairo_surface_t* ImageToCairoSurface(const Image& image) {
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height);
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < image.height; ++y) {
    uint32_t* row = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      row[x] = 0xFF000000u | (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
    }
  }
  cairo_surface_mark_dirty(surface);
  return surface;
}

Image CairoSurfaceToImage(cairo_surface_t* surface) {
  cairo_surface_flush(surface);
  const int w = cairo_image_surface_get_width(surface);
  const int h = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.at(x, y);
      p[0] = (row[x] >> 16) & 0xFF, p[1] = (row[x] >> 8) & 0xFF, p[2] = row[x] & 0xFF;
      p[3] = 255;
    }
  }
  return image;
}

std::string EncodePng(const Image& image) {
  cairo_surface_t* surface = ImageToCairoSurface(image);
  std::string bytes;
  cairo_surface_write_to_png_stream(surface, AppendToString, &bytes);
  cairo_surface_destroy(surface);
  return bytes;
}

bool DecodePng(const std::string& bytes, Image* image) {
  ReadState state{&bytes, 0};
  cairo_surface_t* surface = cairo_image_surface_create_from_png_stream(ReadFromString, &state);
  const bool ok = cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS;
  if (ok) *image = CairoSurfaceToImage(surface);
  cairo_surface_destroy(surface);
  return ok;
}

Image HStack(const std::vector<Image>& images) {
  int w = 0, h = 0;
  for (const Image& im : images) w += im.width, h = std::max(h, im.height);
  Image out(w, h);
  int x0 = 0;
  for (const Image& im : images) {
    for (int y = 0; y < im.height; ++y)
      std::memcpy(out.at(x0, y), im.at(0, y), static_cast<size_t>(im.width) * 4);
    x0 += im.width;
  }
  return out;
}

Image Downsample(const Image& image, int factor) {
  Image out(image.width / factor, image.height / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < factor; ++dy)
        for (int dx = 0; dx < factor; ++dx) {
          const uint8_t* p = image.at(x * factor + dx, y * factor + dy);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      uint8_t* q = out.at(x, y);
      for (int c = 0; c < 4; ++c) q[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
    }
  return out;
}

}  // namespace ipvf
