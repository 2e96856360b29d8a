// SPDX-License-Identifier: MIT
/** \file dt_image.cpp — the difftest's PNG output (divergent frames, seam masks), through
 * OpenImageIO; rows arrive bottom first, as glReadPixels returns them.  Built as a module that
 * cubeshim-difftest loads only for --png (dt_png.c). */
#include <OpenImageIO/imageio.h>

#include <memory>

extern "C" int dt_png_module_write(const char *path, const unsigned char *rgba, int w, int h);

extern "C" int dt_png_module_write(const char *path, const unsigned char *rgba, int w, int h)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return 0;
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec))
        return 0;
    const OIIO::stride_t row = (OIIO::stride_t)w * 4;
    bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgba + (h - 1) * row, OIIO::AutoStride, -row);
    return out->close() && ok;
}
