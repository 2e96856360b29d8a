/* SPDX-License-Identifier: MIT */
/** \file clip_build.h — the clip backend's geometry: a draw's primitives turned into runs of host primitives, one face per cube unit each (pure C, no GL calls).
 *
 * A primitive whose vertices all lie strictly inside one face per unit is kept as it is
 * (same mode, same vertices, same order: the host triangulates, lights and flat-shades it as
 * it would have).  The others are decomposed exactly as Mesa's llvmpipe and softpipe
 * decompose them (draw module, last-vertex convention; determined by rendering, see
 * test_clip_render):
 *     quads            (0,1,3) (1,2,3) or, on llvmpipe's own path, (0,1,2) (0,2,3)
 *     polygon          (i+1, i+2, 0)
 *     quad strip       (0,1,3) (2,0,3), or through the draw pipeline (2,0,3) (0,1,3)
 *                                              strip    (i, i+1, i+2), odd i (i+1, i, i+2)
 *     fan              (0, i+1, i+2)           lines, loops and strips into segments
 * and each triangle that needs it is split (clip_split.h); its pieces are fan-triangulated,
 * keep the triangle's winding, carry edge flag 0 on every edge that is not part of the
 * primitive's boundary, and under flat shading all carry the provoking vertex's colours.
 *
 * A strip some of whose triangles need splitting keeps its other triangles as strips where
 * consecutive ones have the same faces: those sub-strips start at an even vertex of the
 * program's strip (the same winding) and end at a triangle of other faces or a zero-area one,
 * so the host decomposes them into the program's own triangles.
 *
 * Runs are either HOST runs (the original vertices: the host computes lighting and the rest
 * per vertex, as it would have) or CPU runs (generated vertices, whose colours must be the
 * interpolation of the host's per-vertex colours: the caller supplies those when lighting is
 * on).  Every run has one face per cube unit, and each vertex's coordinates for that unit are
 * the face's projective coordinates (s', t', 0, q') = ((sc+|ma|)/2, (tc+|ma|)/2, 0, |ma|).
 */
#pragma once

#include "clip_split.h"
#include "emu.h"

struct clip_packed;
struct clip_memo;
struct clip_corner_win;
struct clip_split_vertex;
struct clip_edge_memo;

#define CLIP_EDGE_MEMO_BITS 11            /* 2048 edges */
#define CLIP_RUN_SLOT_BITS 6              /* get_run's slots: 64 */
#define CLIP_EDGE_MEMO_POINTS 4           /* edges with more points are placed every time */

enum clip_kind { CLIP_HOST, CLIP_CPU };

struct clip_run {
    unsigned char kind;               /* enum clip_kind */
    unsigned char facing;             /* 1: its primitives face the viewer (clip_draw::win) */
    GLenum mode;
    signed char face[CLIP_MAX_UNITS];
    struct cs_emu_vertex *v;          /* the vertices to emit (front colours) */
    struct cs_emu_vertex *back;       /* CPU runs under two-sided lighting: back colours */
    size_t n, cap, cap_back;
    /* GL_TRIANGLE_STRIP runs: the strips, strip k being v[first[k]] .. + count[k] - 1. */
    GLint *first;
    GLsizei *count;
    size_t nstrip, cap_strip;
    double proj[CLIP_MAX_UNITS][16];  /* per unit: the face's projective matrix (src/core) */
    /* A cache entry's runs (clip_cache.h): v packed for emission once, for the attributes
     * packed->attrs (clip_emit.h's struct clip_packed; NULL until first drawn). */
    struct clip_packed *packed;
    unsigned char tie[CLIP_MAX_UNITS][2];   /* per unit and row s', t': clip_tie_axes */
};

/** Lit colours of one vertex: primary rgba, secondary rgb. */
struct clip_lit {
    float color[4];
    float secondary[3];
};

struct clip_build {
    /* Set by the caller before clip_build_mark / clip_build_run. */
    unsigned nunits;                  /* cube units */
    unsigned char unit[CLIP_MAX_UNITS];   /* their GL texture unit numbers */
    double tie_bias[CLIP_MAX_UNITS];  /* their cubes' clip_tie_bias */
    bool ordered;                     /* keep the primitives' order (order-dependent state) */
    bool flat;                        /* SHADE_MODEL is FLAT */
    bool edge_flags;                  /* a polygon mode is not FILL: compute edge flags */
    bool point_mode;                  /* both polygon modes are POINT */
    bool cpu_is_host;                 /* CPU runs need no state of their own: merge them */
    unsigned char facing;             /* internal: of the primitive being built */
    /* internal: per unit, the axes (bit j) whose direction component is 0 at every vertex of
     * the primitive being put, or tiny beside its largest component at every one, where a tie
     * bias may apply (clip_build.c, CLIP_TIE_BIAS, CLIP_TIE_TINY) */
    unsigned char tie_ok[CLIP_MAX_UNITS];
    /* Results of clip_build_run, valid until the next call. */
    struct clip_run *run;
    size_t nrun;
    bool any_cpu;                     /* some run is a CPU run */
    /* internal */
    struct clip_run *pool, *last;
    size_t npool;
    uint16_t slot[1 << CLIP_RUN_SLOT_BITS];   /* get_run: by key hash, a run to try first */
    struct clip_split split;
    struct cs_emu_vertex *gen;        /* a split piece's vertices, generated once each */
    size_t cap_gen;
    struct clip_corner_win **gen_win; /* their window positions (zero_area): in sv */
    size_t cap_gen_win;
    struct clip_split_vertex *sv;     /* per split vertex: what every piece with it takes */
    size_t cap_sv;
    uint32_t sv_stamp;                /* sv[i] is the current triangle's when its stamp is */
    unsigned char *used;              /* per split vertex: a corner of some piece */
    size_t cap_used;
    struct clip_recipe *exact;        /* the split's vertices before they are placed */
    size_t cap_exact, nexact;
    double (*bend_line)[4];           /* per corner bend_boundaries added: its line's ends */
    size_t cap_bend_line;
    struct clip_memo *memo;           /* one cube unit: per vertex its last face coordinates */
    size_t cap_memo;
    uint32_t memo_stamp;              /* memo[i] is this draw's when memo[i].stamp == memo_stamp */
    bool memo_live;                   /* during clip_build_run with one cube unit and rep */
    struct clip_edge_memo *edge_memo; /* placed edge points, by edge (clip_build.c) */
    uint32_t edge_stamp;              /* edge_memo[i] is this draw's when its stamp is */
};

/** The draw being built. */
struct clip_draw {
    GLenum mode;
    const struct cs_emu_vertex *v;
    size_t n;
    const float *dir;                 /* n * 3 * nunits, sanitized (clip_sanitize) */
    const struct clip_vclass *cls;    /* n, from dir */
    /* n, or NULL: per vertex the faces that contain its directions strictly, 3 bits per unit
     * (face + 1), 0 when some unit's direction lies on a face boundary. */
    const uint32_t *strict;
    /* n, or NULL: per vertex an earlier (or the same) vertex whose directions are the same bit
     * for bit, so that its face coordinates are too (a mesh sends each vertex several times). */
    const uint32_t *rep;
    /* n, or NULL (computed when needed): per vertex clip_zero_bits of its directions. */
    const uint32_t *zero;
    /* CPU runs' colours, per vertex (only vertices clip_build_mark marked are read), or NULL:
     * then CPU runs take the vertices' own colours. */
    const struct clip_lit *lit_front, *lit_back;
    /* Units whose coordinates are sent and not the cube units' (the others need not be
     * interpolated). */
    unsigned units_used;
    /* The leading floats of a vertex (position, normal, colours, fog) that are sent: those
     * generated vertices interpolate; 0: all of them. */
    unsigned lead_floats;
    /* GL_QUADS: the host splits this draw's quads along 0-2, (0,1,2) (0,2,3), provoking 3
     * (llvmpipe's own path), instead of the draw module's (0,1,3) (1,2,3). */
    bool quad_diag02;
    /* GL_QUAD_STRIP: the host draws quad i as (i, i+1, i+3) then (i+2, i, i+3) (its direct
     * path), instead of the draw pipeline's (i+2, i, i+3) then (i, i+1, i+3).  The order shows
     * where the two triangles overlap (a concave quad). */
    bool strip_013;
    /* Optional (NULL: not done): the host's object-to-window transform, to place the points
     * generated on a triangle's own edges where the host's snapping of window coordinates
     * cannot change which pixel centres the edge covers (clip_build.c, place_edge_points). */
    const struct clip_window *window;
    /* Optional (NULL: every run faces the viewer): per vertex its normalized device x, y (NaN
     * when w <= 0), and whether counter-clockwise is the front (FRONT_FACE CCW).  Unordered
     * draws keep the primitives that face the viewer apart from the others, so that they can
     * be drawn first: what they hide then fails the depth test before it is shaded. */
    const float *win;
    bool front_ccw;
};

/** Object to window coordinates as the host computes them: clip = mvp * obj (column-major),
 * window = viewport from clip / w; the host rasterizes from window positions rounded to
 * 1/snap of a pixel (llvmpipe and softpipe's draw module: 256). */
struct clip_window {
    double mvp[16];
    double viewport[4];
    double snap;
};

/** First pass: classify the primitives; set mark[i] = 1 for every vertex of a primitive that
 * will become CPU pieces (mark has n entries, zeroed by the caller).  Returns the number of
 * such primitives (0: every run will be a HOST run). */
size_t clip_build_mark(struct clip_build *b, const struct clip_draw *d, unsigned char *mark);

/** Second pass: the runs.  Returns false when out of memory (then nothing should be drawn
 * from the partial result). */
bool clip_build_run(struct clip_build *b, const struct clip_draw *d);

void clip_build_free(struct clip_build *b);

/** Per cube unit k, 4 bits at 4k of directions dir (3 floats per unit): bits 0-2 the axes j
 * whose component is 0 within 2^-20 of the largest (where the tie bias may apply, see
 * clip_build.c), bit 3 the direction is exactly zero. */
uint32_t clip_zero_bits(unsigned nunits, const float *dir);

/** The projective coordinates of direction d (3 doubles) for `face`, or the face centre
 * (1/2, 1/2, 0, 1) when `centre` (a primitive whose directions are all zero: EXT 3.8.10,
 * "If |ma| is zero or very nearly zero, the results ... need not be defined"; cubeshim follows
 * core's rule 5, s = t = 1/2). */
void clip_face_coords(int face, const double d[3], bool centre, GLfloat out[4]);
/** The tie bias (clip_build.c, CLIP_TIE_BIAS) for a cube sampled with these filters whose base
 * level is `width` texels wide (0: unknown). */
double clip_tie_bias(GLenum min_filter, GLenum mag_filter, int width);
