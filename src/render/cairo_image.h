// Conversions between Image (RGBA8) and Cairo's opaque RGB24 surfaces (native-endian
// 0x00RRGGBB per pixel), shared by the PNG codec, the overlays and the UV layout.
#ifndef IPVF_RENDER_CAIRO_IMAGE_H_
#define IPVF_RENDER_CAIRO_IMAGE_H_

#include <cairo.h>

#include "render/image.h"

namespace ipvf {

// A new RGB24 surface holding the image (the caller destroys it).
cairo_surface_t* ImageToCairoSurface(const Image& image);
// The pixels of an image surface (alpha dropped: the images are opaque).
Image CairoSurfaceToImage(cairo_surface_t* surface);

}  // namespace ipvf

#endif  // IPVF_RENDER_CAIRO_IMAGE_H_
