/* SPDX-License-Identifier: MIT */
/** \file dt_png.c — --png: the OpenImageIO writer (dt_image.cpp, module dtpng), loaded when asked.
 *
 * Linked into cubeshim-difftest, OpenImageIO brings ~250 shared libraries into every process:
 * 0.2 s of start-up per batch and, worse, every lazy symbol lookup in every forked sequence
 * (llvmpipe's JIT resolves its helpers by name) walks them all.  So the program loads the
 * module once, in the parent, only when frames are to be written. */
#include "dt.h"

#include <dlfcn.h>

#ifndef DT_PNG_MODULE
#define DT_PNG_MODULE "libdtpng.so"
#endif

static int (*png_write)(const char *path, const unsigned char *rgba, int w, int h);

int dt_png_load(void)
{
    if (png_write)
        return 1;
    /* RTLD_LOCAL: OpenImageIO's symbols stay out of the global scope the GL looks names up in */
    void *m = dlopen(DT_PNG_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (m)
        *(void **)&png_write = dlsym(m, "dt_png_module_write");
    if (!png_write)
        fprintf(stderr, "cubeshim-difftest: error: cannot load %s (%s): no PNG output\n",
                DT_PNG_MODULE, dlerror());
    return png_write != NULL;
}

int dt_write_png(const char *path, const unsigned char *rgba, int w, int h)
{
    return dt_png_load() && png_write(path, rgba, w, h);
}
