/* SPDX-License-Identifier: MIT */
/** \file fallback_maps.h — what the seed's two fallbacks share: maps resampled from a cube's
 * faces on the CPU, cached per cube object, and the per-draw vertex work.
 *
 * The seed (Various Environment Mapping Approaches): "sphere mapping and dual paraboloid mapping
 * ... can generate similar effects using only conventional texture mapping, but both techniques
 * have serious drawbacks".  spheremap.c and paraboloid.c are those techniques: each cube object
 * gets host 2D textures holding its faces resampled (fb_maps, in cs_emu_texture.derived), rebuilt
 * only when the faces change or, for the view-dependent sphere map, when the texture matrix
 * baked into it changes.  The faces are read back with glGetTexImage for the build and the copy
 * is freed at once: the layer keeps no CPU copy of face texels.
 */
#pragma once

#include "emu.h"

#include <GL/glext.h>

#define FB_MAX_MAPS 2

/** The seed's two resamplings. */
enum fb_kind { FB_KIND_SPHERE, FB_KIND_PARABOLOID };

/** How one map's texels are filled: for the point (x, y) in [-1, 1]^2 of map `map`, `n`
 * texels a side, the cube direction to sample (d) and the texel's alpha: a value in [0, 1]
 * replaces the cube's alpha (the paraboloid's hemisphere mask), a negative value keeps the
 * cube's.  *used: the point lies in the part of the map that lookups reach (the disk). */
typedef float (*fb_texel_fn)(const void *user, int map, int n, double x, double y, double d[3],
                             bool *used);

/** What a map set is keyed by and how it is built. */
struct fb_spec {
    enum fb_kind kind;
    int nmaps;
    fb_texel_fn texel;
    const void *user;
    const GLfloat *matrix;        /* texture matrix baked in (sphere map), or NULL */
    bool keep_alpha;              /* map keeps the cube's internal format (else RGBA8) */
    int max_level;                /* mipmapped cubes: the maps' last level (0: all) */
    const char *backend;          /* for messages */
};

/** A cube object's derived maps (cs_emu_texture.derived). */
struct fb_maps {
    enum fb_kind kind;
    GLuint tex[FB_MAX_MAPS];      /* host 2D textures */
    int ntex;
    int size;                     /* texels per side */
    unsigned serial;              /* cs_emu_texture.images_serial they were built from */
    bool valid;                   /* false after cube_changed() */
    bool has_matrix;
    GLfloat matrix[16];           /* the texture matrix baked in */
    unsigned builds;              /* how many times this cube's maps were (re)built */
    double used_fraction;         /* texels whose centre lies in the used disk (of all texels) */
};

/** The maps of `cube` for `spec`, (re)built if the faces changed since, if cube_changed()
 * invalidated them, or if spec->matrix differs from the baked one.  NULL if the cube cannot be
 * resampled (no memory, no readable base level): the unit then draws untextured. */
struct fb_maps *fb_maps_get(struct cs_context *c, struct cs_texture *cube,
                            const struct fb_spec *spec);

/** cube_changed() of both backends: the maps of `cube` are stale. */
void fb_maps_invalidate(struct cs_context *c, struct cs_texture *cube);

/** Total map (re)builds in this process (CUBESHIM_LOG=2 also prints one line per build). */
unsigned fb_total_builds(void);

/** Side of the maps for a cube whose faces are `face_size` texels: the smallest power of two
 * >= 2 * face_size (the sphere map's and paraboloid's texel density at their centre equals the
 * face's at its centre there), clamped to [64, 2048] and to the host's limit.  The environment
 * variable CUBESHIM_FALLBACK_SIZE=N overrides it (for scripts/bench-fallbacks). */
int fb_map_size(const struct cs_context *c, int face_size);

/* ---------------------------------------------------------------------------------------- */
/* Per-draw vertex work */

/** A growable copy of a draw's vertices that the backends rewrite coordinates in. */
struct fb_scratch {
    struct cs_emu_vertex *v;
    size_t cap;
};

/** A copy of g's vertices in s (NULL when out of memory). */
struct cs_emu_vertex *fb_scratch_copy(struct fb_scratch *s, const struct cs_emu_prims *g);
void fb_scratch_free(struct fb_scratch *s);

/** For every CS_UNIT_TEXGEN unit (a 1D/2D/3D texture with a REFLECTION_MAP or NORMAL_MAP
 * coordinate): the layer's texgen into v[].tex[u] (the host applies its own texture matrix), and
 * the unit's coordinate bit added to *attrs. */
void fb_texgen_units(const struct cs_emu_plan *p, struct cs_emu_vertex *v, size_t n,
                     unsigned *attrs);

/** Normalize d in place; false (and d = +Z) for a zero or non-finite vector. */
bool fb_normalize(double d[3]);

/** A unit's texture-environment state, saved and restored exactly around the backends' own
 * (the host's active unit is left as it was). */
struct fb_env {
    GLint i[15];                  /* mode, combine functions, sources, operands */
    GLfloat scale[2];             /* RGB_SCALE, ALPHA_SCALE */
    GLfloat color[4];             /* TEXTURE_ENV_COLOR */
};
void fb_env_save(struct cs_context *c, unsigned unit, struct fb_env *e);
void fb_env_restore(struct cs_context *c, unsigned unit, const struct fb_env *e);

/** The host's active texture unit.  The front end keeps track of which unit it left active
 * on the host, so every helper that selects another (fb_active_unit) gives it back with
 * fb_active_set(c, fb_active_get(c)-taken-before).  No-ops without multitexture. */
GLint fb_active_get(struct cs_context *c);
void fb_active_set(struct cs_context *c, GLint texture_unit_enum);
void fb_active_unit(struct cs_context *c, unsigned unit);
/* GL_TEXTURE_2D on (or off) on the host units in mask: a unit whose map could not be built
 * draws untextured between the plan's begin and end. */
void fb_set_2d(struct cs_context *c, unsigned mask, bool on);
