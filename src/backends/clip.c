/* SPDX-License-Identifier: MIT */
/** \file clip.c — the exact emulation: each primitive split in direction space along the cube's face boundaries, each piece drawn with its face's 2D texture and projective coordinates.
 *
 * DESIGN.md, backend `clip`: per draw the layer computes texgen and the texture matrix per
 * vertex on the CPU (cs_emu_texcoord), splits each primitive in direction space along the face
 * boundaries (clip_split.c, clip_build.c), and draws each piece with its face's 2D texture and
 * the projective coordinates (s', t', q') = ((sc+|ma|)/2, (tc+|ma|)/2, |ma|), so that the
 * host's perspective-correct division yields EXT_texture_cube_map 3.8.10's
 *     s = (sc/|ma| + 1)/2,  t = (tc/|ma| + 1)/2
 * per fragment: the direction the host would interpolate is linear in clip space, so are the
 * face-boundary functions and (s', t', q'), and a piece never leaves its face.
 *
 * What the host computes per vertex from normals and positions (lighting, SPHERE_MAP texgen on
 * another unit) is not linear, so for the vertices this backend generates it is computed here
 * for the original vertices and interpolated (clip_light.c), and those pieces are drawn with
 * that host computation off.  Everything else — colour, fog, texture environment, the other
 * units — is the host's.  No texel of any face is ever read back to the CPU.
 *
 * Pieces of different faces are drawn in separate host draws, grouped per face.  Reordering
 * primitives is invisible only under depth-tested, non-blended drawing; in any other state the
 * primitives' order is kept (more host draws).  GL_QUADS are split as the host would have split
 * the program's draw (clip_probe.c: llvmpipe's own path splits along 0-2, the draw module
 * along 1-3).  Runs go to the host packed (clip_emit.c), and a draw identical to one drawn
 * before reuses its runs (clip_cache.c).
 *
 * Per draw: the host state the runs depend on (read_host_state), the directions and classes
 * of the vertices (vertex_coords), CPU lighting for the vertices of split primitives
 * (cpu_per_vertex), the runs (clip_build_run), emission (emit_all).
 */
#include "clip_build.h"
#include "clip_cache.h"
#include "clip_emit.h"
#include "clip_light.h"
#include "clip_probe.h"
#include "clip_sched.h"
#include "emu.h"

#include "cs_core.h"

#include <GL/glext.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define CLIP_SEEN_BITS 12

struct clip_seen {
    uint32_t stamp, idx;
};

struct clip_ctx {
    struct clip_build b;
    float *dir;
    float *win;                    /* n * 2: normalized device x, y (facing) */
    struct clip_vclass *cls;
    uint32_t *strict;
    uint32_t *rep;                 /* per vertex: the earlier vertex with the same inputs */
    uint32_t *zero;                /* per vertex: clip_zero_bits of its directions */
    bool rep_valid;                /* rep is this draw's (vertex_coords found the repeats) */
    unsigned *uniq;                /* the vertices computed (vertex_coords) */
    size_t nuniq;
    struct cs_emu_vertex *tri;     /* quads runs re-split as triangles */
    size_t cap_tri;
    struct cs_emu_vertex *wv;
    unsigned char *mark;
    struct clip_lit *lit[2];
    size_t cap;
    struct clip_lighting lighting;
    struct clip_quad_rule quads;
    struct clip_emitter emitter;
    struct clip_cache cache;
    struct clip_cache_key key;
    struct clip_seen *seen;        /* recent vertices by input_hash (vertex_coords) */
    uint32_t stamp;                /* entries of this draw: seen[].stamp == stamp */
    bool fences;                   /* the host has glFenceSync (kick) */
    size_t unkicked;               /* vertices drawn since the last fence */
    struct clip_sched sched;       /* where the host's rasterizer threads run (clip_sched.h) */
};

static struct clip_ctx *clip_of(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    if (!*slot && (*slot = calloc(1, sizeof(struct clip_ctx))))
        ((struct clip_ctx *)*slot)->cache.enabled = -1;
    return *slot;
}

static bool reserve(struct clip_ctx *x, size_t n, unsigned nunits)
{
    if (n <= x->cap)
        return true;
    size_t cap = x->cap ? x->cap : 256;
    while (cap < n)
        cap *= 2;
    void *p;
#define RE(field, size)                                                                     \
    if (!(p = realloc(x->field, cap * (size))))                                            \
        return false;                                                                      \
    x->field = p;
    RE(dir, 3 * CLIP_MAX_UNITS * sizeof(float));
    RE(win, 2 * sizeof(float));
    RE(cls, sizeof(struct clip_vclass));
    RE(strict, sizeof(uint32_t));
    RE(rep, sizeof(uint32_t));
    RE(zero, sizeof(uint32_t));
    RE(uniq, sizeof(unsigned));
    RE(wv, sizeof(struct cs_emu_vertex));
    RE(mark, 1);
    RE(lit[0], sizeof(struct clip_lit));
    RE(lit[1], sizeof(struct clip_lit));
#undef RE
    (void)nunits;
    x->cap = cap;
    return true;
}

/* ------------------------------------------------------------------------------------------ */
/* Host state the drawing depends on */

struct host_state {
    bool lighting, two_side, separate_specular;
    bool cpu_lighting;            /* we light the vertices of CPU runs */
    bool stipple;                 /* POLYGON_STIPPLE */
    bool offset;                  /* POLYGON_OFFSET_FILL, _LINE or _POINT */
    bool host_two_side;           /* the host lights both sides (LIGHTING, LIGHT_MODEL_TWO_SIDE) */
    bool cull;
    GLint cull_mode;
    bool front_ccw;               /* FRONT_FACE is CCW */
    unsigned sphere_units;        /* host units with SPHERE_MAP texgen on S or T */
    unsigned sphere_coords[CS_EMU_UNITS];
};

/* May the primitives of one draw be drawn in another order without changing a pixel?  Only
 * when depth testing decides every overlap (writes on, no blending, logic op or stencil). */
static bool order_free(struct cs_context *c)
{
    const struct cs_host *h = c->host;
    if (!h->glIsEnabled(GL_DEPTH_TEST) || h->glIsEnabled(GL_BLEND) ||
        h->glIsEnabled(GL_COLOR_LOGIC_OP) || h->glIsEnabled(GL_STENCIL_TEST))
        return false;
    GLboolean mask = GL_FALSE;
    GLint func = GL_LESS;
    h->glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    h->glGetIntegerv(GL_DEPTH_FUNC, &func);
    return mask && (func == GL_LESS || func == GL_LEQUAL || func == GL_GREATER ||
                    func == GL_GEQUAL);
}

/* Host units (not emulated) whose S or T comes from SPHERE_MAP texgen, which is not linear. */
static void find_sphere_units(struct cs_context *c, const struct cs_emu_plan *p,
                              struct host_state *hs)
{
    unsigned emulated = p->cube_units | p->off_units | p->texgen_units;
    unsigned nunits = c->st.nunits < CS_EMU_UNITS ? c->st.nunits : CS_EMU_UNITS;
    for (unsigned u = 0; u < nunits; u++) {
        const struct cs_unit *un = &c->st.unit[u];
        if ((emulated & (1u << u)) || !un->enabled || !(un->gen_enabled & 3u))
            continue;
        for (int k = 0; k < 2; k++)
            if ((un->gen_enabled & (1u << k)) && un->gen_mode[k] == GL_SPHERE_MAP)
                hs->sphere_coords[u] |= 1u << k;
        if (hs->sphere_coords[u])
            hs->sphere_units |= 1u << u;
    }
}

/* GL 1.3, 2.10.4, SPHERE_MAP for the marked vertices of host unit u, into wv (the pieces are
 * drawn with that texgen off, so the generated vertices interpolate these). */
static void sphere_coords(const struct cs_emu_plan *p, unsigned u, unsigned coords,
                          const struct cs_emu_vertex *v, struct cs_emu_vertex *wv,
                          const unsigned char *mark, size_t n)
{
    double mv[16];
    for (int i = 0; i < 16; i++)
        mv[i] = p->modelview[i];
    struct cs_normal_xform nx;
    cs_normal_xform_init_d(&nx, mv, p->rescale_normal, p->normalize);
    for (size_t i = 0; i < n; i++) {
        if (!mark[i])
            continue;
        double obj[4] = { v[i].pos[0], v[i].pos[1], v[i].pos[2], v[i].pos[3] }, eye[4];
        double n0[3] = { v[i].normal[0], v[i].normal[1], v[i].normal[2] }, nf[3], uu[3], r[3];
        cs_mat4_transform_d(mv, obj, eye);
        cs_normal_to_eye_d(&nx, n0, nf);
        cs_eye_unit_vector_d(eye, uu);
        cs_texgen_reflection_d(uu, nf, r);
        double s, t;
        cs_texgen_sphere_map_d(r, &s, &t);
        if (coords & 1u)
            wv[i].tex[u][0] = (GLfloat)s;
        if (coords & 2u)
            wv[i].tex[u][1] = (GLfloat)t;
    }
}

static void read_host_state(struct cs_context *c, const struct cs_emu_plan *p,
                            struct clip_build *b, struct host_state *hs)
{
    const struct cs_host *h = c->host;
    memset(hs, 0, sizeof *hs);
    GLint shade = GL_SMOOTH, poly[2] = { GL_FILL, GL_FILL };
    h->glGetIntegerv(GL_SHADE_MODEL, &shade);
    h->glGetIntegerv(GL_POLYGON_MODE, poly);
    b->flat = shade == GL_FLAT;
    b->edge_flags = poly[0] != GL_FILL || poly[1] != GL_FILL;
    b->point_mode = poly[0] == GL_POINT && poly[1] == GL_POINT;
    b->ordered = !order_free(c);
    hs->lighting = h->glIsEnabled(GL_LIGHTING);
    /* CUBESHIM_CLIP_HOST_LIGHTING=1: let the host light the generated vertices too (inexact;
     * kept to measure what CPU lighting buys, see scripts/bench-clip). */
    static int host_lighting = -1;
    if (host_lighting < 0) {
        const char *e = getenv("CUBESHIM_CLIP_HOST_LIGHTING");
        host_lighting = e && *e == '1';
    }
    hs->cpu_lighting = hs->lighting && !host_lighting;
    hs->stipple = h->glIsEnabled(GL_POLYGON_STIPPLE);
    hs->offset = h->glIsEnabled(GL_POLYGON_OFFSET_FILL) || h->glIsEnabled(GL_POLYGON_OFFSET_LINE) ||
                 h->glIsEnabled(GL_POLYGON_OFFSET_POINT);
    GLint two_side = 0;
    if (hs->lighting)
        h->glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, &two_side);
    hs->host_two_side = two_side != 0;
    hs->cull = h->glIsEnabled(GL_CULL_FACE);
    h->glGetIntegerv(GL_CULL_FACE_MODE, &hs->cull_mode);
    GLint front = GL_CCW;
    h->glGetIntegerv(GL_FRONT_FACE, &front);
    hs->front_ccw = front == GL_CCW;
    find_sphere_units(c, p, hs);
}

/* ------------------------------------------------------------------------------------------ */
/* GL_QUADS and GL_QUAD_STRIP: the host's split and order for this draw */

typedef float clip_v4f __attribute__((vector_size(16)));
typedef int32_t clip_v4i __attribute__((vector_size(16)));

/* Does some vertex of the draw lie outside the view volume (so that the host's draw needs
 * clipping)?  GL 1.3, 2.11: "-wc <= xc <= wc, -wc <= yc <= wc, -wc <= zc <= wc". */
static bool needs_clipping(const struct cs_emu_plan *p, const struct cs_emu_vertex *v, size_t n)
{
    double mv[16], pr[16], m[16];
    for (int i = 0; i < 16; i++)
        mv[i] = p->modelview[i], pr[i] = p->projection[i];
    cs_mat4_mul_d(pr, mv, m);
    /* Rounded to float, as the host transforms: a vertex within rounding of the volume's
     * boundary is decided as the host decides it only approximately either way. */
    /* The four rows at once, each the same float operations in the same order as
     * c[r] = f[r] o0 + f[4 + r] o1 + f[8 + r] o2 + f[12 + r] o3 (no fused multiply-add). */
    clip_v4f col[4];
    for (int j = 0; j < 4; j++)
        for (int r = 0; r < 4; r++)
            col[j][r] = (float)m[4 * j + r];
    const clip_v4i lane_w = { 0, 0, 0, -1 };
    /* Without a branch per vertex: the answers of a block of vertices are and-ed (a NaN
     * coordinate fails every comparison: outside, as before). */
    for (size_t i = 0; i < n;) {
        size_t end = n - i > 64 ? i + 64 : n;
        clip_v4i inside = { -1, -1, -1, -1 };
        for (; i < end; i++) {
            const GLfloat *o = v[i].pos;
            clip_v4f c = col[0] * o[0] + col[1] * o[1] + col[2] * o[2] + col[3] * o[3];
            clip_v4f w = { c[3], c[3], c[3], c[3] };
            inside &= ((c >= -w) & (c <= w)) | lane_w;   /* x, y, z within [-w, w] */
        }
        if (!(inside[0] & inside[1] & inside[2]))
            return true;
    }
    return false;
}

/* The host's answer (clip_probe.h) for a draw of these vertices, given this way.  A condition
 * that sends the draw down another path than plain arrays decides, whatever the source; none:
 * the source's. */
static bool path_rule(const struct clip_ctx *x, const struct clip_path_rule *r,
                      const struct cs_emu_plan *p, unsigned source, const struct cs_emu_vertex *v,
                      size_t n, const struct host_state *hs)
{
    if (!x->quads.known)
        return false;
    bool base = source == CS_SOURCE_ELEMENTS ? r->elements
                : source == CS_SOURCE_LIST   ? r->list
                                             : r->arrays;
    /* Measured on llvmpipe: flat shading with lighting and polygon stipple take the draw
     * module's path; so does a draw with a vertex outside the view volume; on softpipe also
     * polygon offset and two-sided lighting (quad strips).  (Not modelled: llvmpipe merging
     * consecutive glBegin/glEnd blocks into one draw, whose clipping test then covers them
     * all — two GL_QUADS blocks, one needing clipping, are both split 1-3: seeds 5350, 1971
     * and 7632, the last a glArrayElement block and a glRect (tests/difftest/README.md) — and
     * flat lit drawing with neither depth test nor a texture environment reading the colour,
     * which stays on llvmpipe's path.) */
    if (x->b.flat && hs->lighting && r->flat_lit != r->arrays)
        return r->flat_lit;
    if (hs->stipple && r->stipple != r->arrays)
        return r->stipple;
    if (hs->offset && r->offset != r->arrays)
        return r->offset;
    if (hs->host_two_side && r->two_side != r->arrays)
        return r->two_side;
    /* Clipping sends a list's or an element draw down the pipeline too (a clipped quad strip
     * from a display list: regress/clip-quad-strip-list-clipped, seed 6503). */
    if (r->arrays_clipped != r->arrays && needs_clipping(p, v, n))
        return r->arrays_clipped;
    return base;
}

/* Would the host split along 0-2 the quads of a draw of these vertices, given this way? */
static bool quad_rule(const struct clip_ctx *x, const struct cs_emu_plan *p, unsigned source,
                      const struct cs_emu_vertex *v, size_t n, const struct host_state *hs)
{
    return path_rule(x, &x->quads.quads, p, source, v, n, hs);
}

static bool quads_along_02(struct clip_ctx *x, const struct cs_emu_plan *p,
                           const struct cs_emu_prims *g, const struct host_state *hs)
{
    /* Only the vertices of whole quads reach the host's clip test (GL 1.x 2.6.1: an
     * incomplete last quad is ignored; Mesa trims it before drawing): a trailing vertex
     * outside the volume does not send the draw down the draw module's path
     * (regress/clip-quads-trailing-vertex-split). */
    return g->mode == GL_QUADS && quad_rule(x, p, g->source, g->v, g->n & ~(size_t)3, hs);
}

/* Does the host draw quad i of this quad strip as (i, i+1, i+3) then (i+2, i, i+3)?  The order
 * shows where the two overlap (regress/clip-quad-strip-triangle-order, seed 5180). */
static bool strip_013_first(struct clip_ctx *x, const struct cs_emu_plan *p,
                            const struct cs_emu_prims *g, const struct host_state *hs)
{
    return g->mode == GL_QUAD_STRIP &&
           path_rule(x, &x->quads.strip, p, g->source, g->v, g->n & ~(size_t)1, hs);
}

/* ------------------------------------------------------------------------------------------ */
/* Emission */

static bool polygon_mode(GLenum mode)
{
    return mode == GL_TRIANGLES || mode == GL_TRIANGLE_STRIP || mode == GL_TRIANGLE_FAN ||
           mode == GL_QUADS || mode == GL_QUAD_STRIP || mode == GL_POLYGON;
}

struct emit {
    struct cs_context *c;
    struct clip_ctx *x;
    bool quads02;                 /* GL_QUADS: the host splits the program's quads along 0-2 */
    const struct cs_emu_plan *p;
    const struct clip_build *b;
    const struct host_state *hs;
    unsigned attrs;               /* HOST runs */
    unsigned cpu_attrs;           /* CPU runs */
    signed char bound[CS_EMU_UNITS];
    bool cpu_state;
    bool keep;                    /* the runs are a cache entry's: pack them once (clip_run::packed) */
    bool regroup;                 /* unordered filled polygons: runs grouped by face (emit_group) */
    GLint active;
    bool color_sum_was;
    GLfloat color[4], secondary[4];
};

/* Switch between the host's per-vertex computations (HOST runs) and ours (CPU runs). */
static void cpu_state(struct emit *e, bool on)
{
    if (e->cpu_state == on)
        return;
    const struct cs_host *h = e->c->host;
    if (e->hs->cpu_lighting) {
        (on ? h->glDisable : h->glEnable)(GL_LIGHTING);
        if (e->hs->separate_specular && !e->color_sum_was)
            (on ? h->glEnable : h->glDisable)(GL_COLOR_SUM);
    }
    for (unsigned u = 0; e->hs->sphere_units >> u; u++) {
        if (!(e->hs->sphere_units & (1u << u)))
            continue;
        if (e->c->info.multitexture)
            h->glActiveTexture(GL_TEXTURE0 + u);
        for (int k = 0; k < 2; k++)
            if (e->hs->sphere_coords[u] & (1u << k))
                (on ? h->glDisable : h->glEnable)(k ? GL_TEXTURE_GEN_T : GL_TEXTURE_GEN_S);
    }
    if (e->hs->sphere_units && e->c->info.multitexture)
        h->glActiveTexture((GLenum)e->active);
    e->cpu_state = on;
}

static void bind_faces(struct emit *e, const struct clip_run *r)
{
    bool same = true;
    signed char face[CS_EMU_UNITS];
    memset(face, -1, sizeof face);
    for (unsigned k = 0; k < e->b->nunits; k++) {
        face[e->b->unit[k]] = r->face[k];
        same &= e->bound[e->b->unit[k]] == r->face[k];
    }
    if (same)
        return;
    cs_emu_host_faces(e->c, e->p, face);
    memcpy(e->bound, face, sizeof face);
}

/* A CPU run of triangles under two-sided lighting: the host's culling picks the side. */
static void emit_two_sided(struct emit *e, const struct clip_run *r)
{
    const struct cs_host *h = e->c->host;
    GLint mode = e->hs->cull_mode;
    bool cull = e->hs->cull;
    bool want_front = !(cull && (mode == GL_FRONT || mode == GL_FRONT_AND_BACK));
    bool want_back = !(cull && (mode == GL_BACK || mode == GL_FRONT_AND_BACK));
    if (!cull)
        h->glEnable(GL_CULL_FACE);
    if (want_front) {
        h->glCullFace(GL_BACK);
        clip_emit(e->c, &e->x->emitter, r->mode, r->v, r->n, e->cpu_attrs);
    }
    if (want_back) {
        h->glCullFace(GL_FRONT);
        clip_emit(e->c, &e->x->emitter, r->mode, r->back, r->n, e->cpu_attrs);
    }
    h->glCullFace((GLenum)mode);
    if (!cull)
        h->glDisable(GL_CULL_FACE);
}

/* Run r as it is (its strips as one multi-draw), packed once and kept in r when it is a
 * cache entry's (drawn again frame after frame: no packing then; the entry frees it). */
static void emit_plain(struct emit *e, struct clip_run *r, GLenum mode, unsigned attrs)
{
    const GLint *first = r->nstrip ? r->first : NULL;
    size_t nprim = r->nstrip ? r->nstrip : 1;
    if (e->keep) {
        if (!r->packed)
            r->packed = calloc(1, sizeof *r->packed);
        if (r->packed && ((r->packed->buf && r->packed->attrs == attrs) ||
                          clip_emit_pack(e->c, r->packed, r->v, r->n, attrs))) {
            clip_emit_packed(e->c, &e->x->emitter, mode, r->packed, r->n, first, r->count, nprim);
            return;
        }
    }
    clip_emit_multi(e->c, &e->x->emitter, mode, r->v, r->n, attrs, first, r->count, nprim);
}

/* A run of whole quads: the host must split them as it would have split the program's draw
 * (e->quads02), but its choice for our draw depends on our draw's vertices (clipping).  When
 * the two differ, the run goes as triangles (0,1,3) (1,2,3) — the host's other split, whose
 * provoking vertex is the quads' own. */
static void emit_quads(struct emit *e, struct clip_run *r)
{
    /* Split along 0-2 for the program's draw: nothing of it needs clipping, so nothing of the
     * run does, and the host splits the run the same way. */
    if (e->quads02 || !quad_rule(e->x, e->p, CS_SOURCE_ARRAYS, r->v, r->n, e->hs)) {
        emit_plain(e, r, GL_QUADS, e->attrs);
        return;
    }
    size_t nq = r->n / 4;
    if (6 * nq > e->x->cap_tri) {
        void *q = realloc(e->x->tri, 6 * nq * sizeof *e->x->tri);
        if (!q) {
            cs_error_once("oom-clip", "out of memory: the clip backend skips a draw");
            return;
        }
        e->x->tri = q;
        e->x->cap_tri = 6 * nq;
    }
    static const int split[6] = { 0, 1, 3, 1, 2, 3 };
    for (size_t q = 0; q < nq; q++)
        for (int k = 0; k < 6; k++) {
            struct cs_emu_vertex *t = &e->x->tri[6 * q + k];
            *t = r->v[4 * q + split[k]];
            if (e->b->edge_flags && (k == 1 || k == 5))
                t->edge = 0;                /* the diagonal 1-3 starts at 1 and at 3 */
        }
    clip_emit(e->c, &e->x->emitter, GL_TRIANGLES, e->x->tri, 6 * nq, e->attrs);
}

static void emit_run(struct emit *e, struct clip_run *r)
{
    if (!r->n)
        return;
    cpu_state(e, r->kind == CLIP_CPU);
    bind_faces(e, r);
    if (r->kind == CLIP_CPU && e->hs->two_side && r->back && r->mode == GL_TRIANGLES)
        emit_two_sided(e, r);
    else if (r->mode == GL_QUADS)
        emit_quads(e, r);
    else
        emit_plain(e, r, r->mode, r->kind == CLIP_CPU ? e->cpu_attrs : e->attrs);
}

/* Are run r's faces those bound now (bind_faces would bind nothing)? */
static bool faces_bound(const struct emit *e, const struct clip_run *r)
{
    for (unsigned k = 0; k < e->b->nunits; k++)
        if (e->bound[e->b->unit[k]] != r->face[k])
            return false;
    return true;
}

/* The unordered runs of this kind and facing, those of the faces bound first, then by first
 * run of other faces each followed by the other runs of its faces: each bind of a face to
 * the host makes llvmpipe store its whole fragment state (~28K instructions) in the scene
 * at the next draw, where the runs in the order they were made (quads and triangles of each
 * face apart) bound each face about twice.  Only filled polygons (emit::regroup), as parts
 * regroup runs (part_prims): lines and polygon modes LINE and POINT draw pixels twice at equal
 * depth where neighbours meet, and there the order decides. */
static void emit_group(struct emit *e, const struct clip_build *b, int kind, int facing)
{
    uint64_t done = 0;                    /* the first 64 runs (more: in the order made) */
    for (size_t i = 0; i < b->nrun; i++) {
        struct clip_run *r = &b->run[i];
        if (r->kind != kind || r->facing != facing || (i < 64 && (done >> i & 1)))
            continue;
        if (i < 64 && e->regroup && !faces_bound(e, r)) {
            for (size_t j = i + 1; j < b->nrun && j < 64; j++) {
                struct clip_run *s = &b->run[j];
                if (s->kind == kind && s->facing == facing && !(done >> j & 1) &&
                    faces_bound(e, s)) {
                    r = s;
                    i--;                  /* run i again afterwards */
                    break;
                }
            }
        }
        size_t at = (size_t)(r - b->run);
        if (at < 64)
            done |= UINT64_C(1) << at;
        emit_run(e, r);
    }
}

static void emit_all(struct cs_context *c, const struct cs_emu_plan *p, struct clip_ctx *x,
                     struct clip_build *b, const struct host_state *hs, unsigned attrs,
                     bool quads02, const struct cs_emu_vertex *last, bool keep, GLenum mode)
{
    const struct cs_host *h = c->host;
    struct emit e = { .c = c, .x = x, .quads02 = quads02, .p = p, .b = b, .hs = hs,
                      .attrs = attrs, .cpu_attrs = attrs, .keep = keep, .active = GL_TEXTURE0 };
    memset(e.bound, -1, sizeof e.bound);
    e.regroup = !b->ordered && !b->edge_flags && !b->point_mode && polygon_mode(mode);
    bool colors = b->any_cpu && hs->cpu_lighting;
    if (colors) {
        e.cpu_attrs |= CS_ATTR_COLOR | CS_ATTR_SECONDARY;
        h->glGetFloatv(GL_CURRENT_COLOR, e.color);
        h->glGetFloatv(GL_CURRENT_SECONDARY_COLOR, e.secondary);
        e.color_sum_was = h->glIsEnabled(GL_COLOR_SUM);
    }
    for (unsigned u = 0; hs->sphere_units >> u; u++)
        if (hs->sphere_units & (1u << u))
            e.cpu_attrs |= CS_ATTR_TEX0 << u;
    cs_emu_host_begin(c, p);
    if (hs->sphere_units && c->info.multitexture)
        h->glGetIntegerv(GL_ACTIVE_TEXTURE, &e.active);
    clip_emit_begin(c, &x->emitter);
    if (b->ordered) {
        for (size_t i = 0; i < b->nrun; i++)
            emit_run(&e, &b->run[i]);
    } else {
        /* What faces the viewer first (clip_draw::win), then the rest. */
        for (int f = 1; f >= 0; f--)
            for (int kind = CLIP_HOST; kind <= CLIP_CPU; kind++)
                emit_group(&e, b, kind, f);
    }
    clip_emit_end(c, &x->emitter);
    cpu_state(&e, false);
    cs_emu_host_end(c, p);
    clip_emit_restore(c, &x->emitter, last);
    if (colors) {
        h->glColor4fv(e.color);
        h->glSecondaryColor3fv(e.secondary);
    }
}

/* ------------------------------------------------------------------------------------------ */
/* A draw */

/* Directions (cube units, texture matrix applied), their classes, and CPU texture
 * coordinates (texgen units) of vertices index[0 .. n-1] (0 .. n-1 when index is NULL). */
static void coords_of(const struct cs_emu_plan *p, struct clip_ctx *x,
                      const struct cs_emu_prims *g, struct cs_emu_vertex *wv,
                      const unsigned *index, size_t n)
{
    const struct clip_build *b = &x->b;
    unsigned k3 = 3 * b->nunits;
    /* EXT 3.8.10: "The q coordinate can be ignored since it merely scales the vector without
     * affecting the direction." */
    for (unsigned k = 0; k < b->nunits; k++)
        cs_emu_texcoords(p, b->unit[k], g->v, index, n, x->dir + 3 * k, k3, 3);
    if (wv)
        for (unsigned u = 0; p->texgen_units >> u; u++)
            if (p->texgen_units & (1u << u))
                cs_emu_texcoords(p, u, g->v, index, n, wv[0].tex[u],
                                 sizeof *wv / sizeof(GLfloat), 4);
    for (size_t k = 0; k < n; k++) {
        size_t i = index ? index[k] : k;
        float *d = x->dir + k3 * i;
        clip_sanitize(b->nunits, d);
        clip_classify(b->nunits, d, &x->cls[i]);
        uint32_t t = 0;
        for (unsigned u = 0; u < b->nunits; u++) {
            int f = clip_strict_face(&x->cls[i], u);
            if (f < 0) {
                t = 0;
                break;
            }
            t |= (uint32_t)(f + 1) << (3 * u);
        }
        x->strict[i] = t;
        x->zero[i] = clip_zero_bits(b->nunits, d);
    }
}

static inline uint64_t differ_dwords(const void *a, const void *b, size_t n)
{
    uint64_t d = 0;
    for (size_t k = 0; k < n; k++) {
        uint64_t x, y;
        memcpy(&x, (const char *)a + 8 * k, sizeof x);
        memcpy(&y, (const char *)b + 8 * k, sizeof y);
        d |= x ^ y;
    }
    return d;
}

/* What those depend on: the position, the normal and the coordinates of the units the layer
 * computes (cs_emu_texcoord's inputs; the plan is the draw's).  Bit for bit (as memcmp: -0 and
 * 0 differ, a NaN equals its own bits), without a call. */
static bool same_inputs(const struct cs_emu_vertex *a, const struct cs_emu_vertex *b,
                        unsigned units)
{
    _Static_assert(offsetof(struct cs_emu_vertex, normal) == 4 * sizeof(float) &&
                   offsetof(struct cs_emu_vertex, color) == 7 * sizeof(float),
                   "position and normal lead the record");
    uint32_t za, zb;                      /* the normal's z: the 7th float, after 3 dwords */
    memcpy(&za, &a->normal[2], sizeof za);
    memcpy(&zb, &b->normal[2], sizeof zb);
    uint64_t d = differ_dwords(a, b, 3) | (za ^ zb);
    for (unsigned u = 0; units >> u; u++)
        if (units & (1u << u))
            d |= differ_dwords(a->tex[u], b->tex[u], 2);
    return d == 0;
}

/* Of what same_inputs compares, the position and the normal, 8 bytes at a time (the hash of
 * equal inputs is equal). */
static unsigned input_hash(const struct cs_emu_vertex *v)
{
    uint64_t w[3];
    uint32_t last;
    memcpy(w, v->pos, sizeof w);
    memcpy(&last, &v->normal[2], sizeof last);
    uint64_t h = last;
    for (int k = 0; k < 3; k++)
        h = (h ^ w[k]) * UINT64_C(0x9e3779b97f4a7c15);
    return (unsigned)(h >> (64 - CLIP_SEEN_BITS));
}

/* coords_of every vertex.  A vertex whose inputs are bit for bit those of an earlier one
 * takes its results (a mesh of quads sends each vertex four times, a joined strip twice):
 * a table of recent vertices by hash finds them.  When the first vertices show few repeats,
 * all go in one batch. */
static void vertex_coords(const struct cs_emu_plan *p, struct clip_ctx *x,
                          const struct cs_emu_prims *g, struct cs_emu_vertex *wv)
{
    const struct clip_build *b = &x->b;
    unsigned k3 = 3 * b->nunits, units = wv ? p->texgen_units : 0;
    for (unsigned k = 0; k < b->nunits; k++)
        units |= 1u << b->unit[k];
    x->rep_valid = false;
    if (!x->seen && g->n >= 64)
        x->seen = calloc((size_t)1 << CLIP_SEEN_BITS, sizeof *x->seen);
    if (!x->seen || g->n < 64 || g->n > UINT32_MAX) {
        coords_of(p, x, g, wv, NULL, g->n);
        return;
    }
    if (++x->stamp == 0) {
        memset(x->seen, 0, ((size_t)1 << CLIP_SEEN_BITS) * sizeof *x->seen);
        x->stamp = 1;
    }
    size_t nuniq = 0;
    for (size_t i = 0; i < g->n; i++) {
        if (i == 256 && i - nuniq < 32) {
            coords_of(p, x, g, wv, NULL, g->n);
            return;
        }
        struct clip_seen *s = &x->seen[input_hash(&g->v[i])];
        if (s->stamp == x->stamp && same_inputs(&g->v[s->idx], &g->v[i], units)) {
            x->rep[i] = s->idx;
        } else {
            s->stamp = x->stamp;
            s->idx = (uint32_t)i;
            x->rep[i] = (uint32_t)i;
            x->uniq[nuniq++] = (unsigned)i;
        }
    }
    coords_of(p, x, g, wv, x->uniq, nuniq);
    x->rep_valid = true;
    x->nuniq = nuniq;
    for (size_t i = 0; i < g->n; i++) {
        size_t r = x->rep[i];
        if (r == i)
            continue;
        if (k3 == 3)
            memcpy(x->dir + 3 * i, x->dir + 3 * r, 3 * sizeof *x->dir);
        else
            memcpy(x->dir + k3 * i, x->dir + k3 * r, k3 * sizeof *x->dir);
        x->cls[i] = x->cls[r];
        x->strict[i] = x->strict[r];
        x->zero[i] = x->zero[r];
        if (wv)
            for (unsigned u = 0; p->texgen_units >> u; u++)
                if (p->texgen_units & (1u << u))
                    memcpy(wv[i].tex[u], wv[r].tex[u], sizeof wv[i].tex[u]);
    }
}

/* Lighting and SPHERE_MAP for the vertices of the primitives that will be split. */
static void cpu_per_vertex(struct cs_context *c, const struct cs_emu_plan *p, struct clip_ctx *x,
                           const struct cs_emu_prims *g, struct cs_emu_vertex *wv,
                           struct host_state *hs, struct clip_draw *d)
{
    if (hs->cpu_lighting) {
        clip_light_read(c, p, &x->lighting);
        hs->two_side = x->lighting.two_side;
        hs->separate_specular = x->lighting.separate_specular;
        for (size_t i = 0; i < g->n; i++)
            if (x->mark[i])
                clip_light_vertex(&x->lighting, &g->v[i], &x->lit[0][i],
                                  hs->two_side ? &x->lit[1][i] : NULL);
        d->lit_front = x->lit[0];
        d->lit_back = hs->two_side ? x->lit[1] : NULL;
    }
    for (unsigned u = 0; hs->sphere_units >> u; u++)
        if (hs->sphere_units & (1u << u))
            sphere_coords(p, u, hs->sphere_coords[u], g->v, wv, x->mark, g->n);
}

struct light_reader {
    struct cs_context *c;
    const struct cs_emu_plan *p;
};

static void read_lighting(void *ctx, struct clip_lighting *L)
{
    const struct light_reader *r = ctx;
    clip_light_read(r->c, r->p, L);
}

/* The key of a draw for the cache (everything its runs depend on besides the vertices). */
static void cache_key(struct clip_cache_key *k, const struct cs_emu_plan *p,
                      const struct cs_emu_prims *g, const struct clip_build *b,
                      const struct host_state *hs, unsigned attrs, bool quads02)
{
    memset(k, 0, sizeof *k);
    k->mode = g->mode;
    k->attrs = attrs;
    k->source = g->source;
    k->n = g->n;
    memcpy(&k->plan, p, sizeof *p);
    const bool f[] = { b->ordered, b->flat, b->edge_flags, b->point_mode, b->cpu_is_host,
                       quads02, hs->cpu_lighting, hs->front_ccw };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        k->flags[i] = f[i];
    k->sphere_units = hs->sphere_units;
    memcpy(k->sphere_coords, hs->sphere_coords, sizeof k->sphere_coords);
    memcpy(k->tie_bias, b->tie_bias, sizeof k->tie_bias);
}

static unsigned draw_attrs(const struct cs_emu_plan *p, const struct cs_emu_prims *g,
                           const struct clip_build *b, const struct host_state *hs)
{
    unsigned attrs = g->attrs | (b->edge_flags ? CS_ATTR_EDGE : 0);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++)
        if ((p->cube_units | p->texgen_units | hs->sphere_units) & (1u << u))
            attrs |= CS_ATTR_TEX0 << u;
    return attrs;
}

/* The host's object-to-window transform (Mesa's rasterizers snap window positions to 1/256
 * of a pixel: llvmpipe FIXED_ORDER 8). */
static void window_of(const struct cs_emu_plan *p, struct clip_window *w)
{
    double mv[16], pr[16];
    for (int i = 0; i < 16; i++)
        mv[i] = p->modelview[i], pr[i] = p->projection[i];
    cs_mat4_mul_d(pr, mv, w->mvp);
    for (int i = 0; i < 4; i++)
        w->viewport[i] = p->viewport[i];
    w->snap = 256;
}

/* The leading floats of struct cs_emu_vertex that a draw of these attributes sends: the
 * position, and up to the last of normal, colour, secondary colour, fog sent. */
static unsigned lead_floats(unsigned attrs)
{
    size_t end = offsetof(struct cs_emu_vertex, normal);
    if (attrs & CS_ATTR_NORMAL)
        end = offsetof(struct cs_emu_vertex, color);
    if (attrs & CS_ATTR_COLOR)
        end = offsetof(struct cs_emu_vertex, secondary);
    if (attrs & CS_ATTR_SECONDARY)
        end = offsetof(struct cs_emu_vertex, fog);
    if (attrs & CS_ATTR_FOG)
        end = offsetof(struct cs_emu_vertex, edge);
    return (unsigned)(end / sizeof(float));
}

/* Normalized device x, y of every vertex (NaN behind the eye), for the primitives' facing:
 * only the order of the runs depends on it, so float is enough.  When vertex_coords found the
 * repeats, each is computed once (a repeat has its representative's position bit for bit). */
static void device_xy(const struct clip_window *w, const struct clip_ctx *x,
                      const struct cs_emu_vertex *v, size_t n, float *xy)
{
    /* Clip x, y, w at once (needs_clipping's vectors: per lane the float operations of
     * m[r] o0 + m[4 + r] o1 + m[8 + r] o2 + m[12 + r] o3, in that order). */
    clip_v4f col[4];
    for (int j = 0; j < 4; j++)
        for (int r = 0; r < 4; r++)
            col[j][r] = (float)w->mvp[4 * j + r];
    size_t count = x->rep_valid ? x->nuniq : n;
    for (size_t k = 0; k < count; k++) {
        size_t i = x->rep_valid ? x->uniq[k] : k;
        const GLfloat *o = v[i].pos;
        float *out = xy + 2 * i;
        clip_v4f c = col[0] * o[0] + col[1] * o[1] + col[2] * o[2] + col[3] * o[3];
        if (c[3] > 0) {
            out[0] = c[0] / c[3];
            out[1] = c[1] / c[3];
        } else {
            out[0] = out[1] = NAN;
        }
    }
    if (x->rep_valid)
        for (size_t i = 0; i < n; i++)
            if (x->rep[i] != i)
                memcpy(xy + 2 * i, xy + 2 * x->rep[i], 2 * sizeof *xy);
}

/* Coordinates, classes, CPU colours and the runs of a draw not in the cache.  Returns whether
 * lighting was done here (the runs then depend on it). */
static bool build(struct cs_context *c, const struct cs_emu_plan *p, struct clip_ctx *x,
                  const struct cs_emu_prims *g, struct host_state *hs, unsigned attrs,
                  bool quads02, bool *ok)
{
    struct clip_build *b = &x->b;
    /* A working copy of the vertices when some of their coordinates are the layer's. */
    bool copy = p->texgen_units || hs->sphere_units;
    struct cs_emu_vertex *wv = copy ? x->wv : NULL;
    if (copy)
        memcpy(wv, g->v, g->n * sizeof *wv);
    vertex_coords(p, x, g, wv);
    struct clip_draw d = { .mode = g->mode, .v = copy ? wv : g->v, .n = g->n, .dir = x->dir,
                           .cls = x->cls, .strict = x->strict, .zero = x->zero, .quad_diag02 = quads02,
                           .strip_013 = quads02,
                           .units_used = (attrs / CS_ATTR_TEX0) & ((1u << CS_EMU_UNITS) - 1) &
                                         ~p->cube_units,
                           .lead_floats = lead_floats(attrs | (hs->cpu_lighting ? CS_ATTR_COLOR | CS_ATTR_SECONDARY : 0)) };
    d.rep = x->rep_valid ? x->rep : NULL;
    struct clip_window win;
    window_of(p, &win);
    d.window = &win;
    /* Only in polygon mode FILL: in LINE and POINT modes neighbours draw their shared edges
     * and vertices at equal depths, where the order decides. */
    if (!b->ordered && !b->edge_flags && polygon_mode(g->mode)) {
        device_xy(&win, x, g->v, g->n, x->win);
        d.win = x->win;
        d.front_ccw = hs->front_ccw;
    }
    bool lit = false;
    if (b->nunits && (hs->cpu_lighting || hs->sphere_units)) {
        memset(x->mark, 0, g->n);
        if (clip_build_mark(b, &d, x->mark)) {
            cpu_per_vertex(c, p, x, g, wv, hs, &d);
            lit = hs->cpu_lighting;
        }
    }
    *ok = clip_build_run(b, &d);
    return lit;
}

/* One draw, or one part of a draw: its runs from the cache or built, then drawn.  Returns
 * whether they came from the cache. */
static bool draw_part(struct cs_context *c, const struct cs_emu_plan *p, struct clip_ctx *x,
                      const struct cs_emu_prims *g, struct host_state hs, unsigned attrs,
                      bool quads02)
{
    struct clip_build *b = &x->b;
    const struct cs_emu_vertex *last = g->n ? &g->v[g->n - 1] : NULL;
    bool cache = clip_cache_enabled(&x->cache);
    uint64_t hash = 0;
    if (cache) {
        cache_key(&x->key, p, g, b, &hs, attrs, quads02);
        hash = clip_cache_hash(&x->key, g->v);
        struct light_reader lr = { c, p };
        struct clip_cache_entry *e = clip_cache_find(&x->cache, hash, &x->key, g->v,
                                                           read_lighting, &lr);
        if (e) {
            struct clip_build view = *b;
            view.run = e->runs;
            view.nrun = e->nrun;
            view.any_cpu = e->any_cpu;
            if (e->key.lit) {
                hs.two_side = e->key.lighting.two_side;
                hs.separate_specular = e->key.lighting.separate_specular;
            }
            emit_all(c, p, x, &view, &hs, attrs, quads02, last, true, g->mode);
            return true;
        }
    }
    bool ok;
    bool lit = build(c, p, x, g, &hs, attrs, quads02, &ok);
    if (!ok) {
        cs_error_once("oom-clip", "out of memory: the clip backend skips a draw");
        return false;
    }
    emit_all(c, p, x, b, &hs, attrs, quads02, last, false, g->mode);
    if (cache) {
        x->key.lit = lit;
        if (lit)
            memcpy(&x->key.lighting, &x->lighting, sizeof x->lighting);
        clip_cache_offer(&x->cache, hash, &x->key, g->v, b);
    }
    return false;
}

/* llvmpipe rasterizes in threads of its own, but only what was flushed: a large draw goes in
 * parts of whole primitives, and after each part (and after a run of small draws) the host
 * is asked to start on what it has (a fence: a flush without glFlush's copy to OSMesa's
 * buffer), so the next part is built while the last one is rasterized.  The first part is
 * small (the rasterizer idles until it is drawn), the next ones double up to
 * CLIP_PART_MAX vertices, and the last ones are small again (the rasterizer's work after
 * the main thread is done).  While this thread builds, llvmpipe's two rasterizer threads
 * share the other core of two, and they are the frame's critical path (the turning sphere:
 * 43M instructions per frame of theirs, 31M of this thread's; 41M and 8M under native), so a
 * part must be flushed before they are done with the last one: with parts of up to 4096
 * vertices they sat idle ~0.4 ms per frame (perf sched, quiet machine) while the sphere's
 * first 4096-vertex part, across the face boundaries, was built.  The pixels are those of one
 * draw: parts are split only where the host's own draw has no state between primitives
 * (independent primitives), and where regrouping the runs cannot show (see part_prims).
 * Where the rasterizer threads run meanwhile is clip_sched.h's: left to the kernel, one of them
 * woken while this thread builds waits behind it on this thread's CPU, its partner waits for it
 * at the scene's barrier, and the other CPU idles.
 * Runs from the cache (clip_cache.h: a still view) are quick to draw, as the program's own
 * draw would be, so they are not kicked: the rasterizer threads then sleep until the
 * program's glFinish flushes the whole frame at once, as under native, and that flush wakes
 * them cold, so that the kernel spreads them over both cores.  Kicked while this thread runs,
 * they share one core and stay there after it waits (perf sched: for 1.8-2.5 ms of a turning
 * frame one core idled while both rasterizer threads took turns on the other; each wakes the
 * other at the scene's barriers on its own core, the woken one preempts the waker, and a task
 * that ran less than 0.5 ms ago is not migrated).
 * CUBESHIM_CLIP_PARTS=0: one part per draw, no fence (to measure what it buys);
 * CUBESHIM_CLIP_KICK_CACHED=1: cached runs kicked as built ones (the schedule before).
 * CUBESHIM_CLIP_PART_FIRST and CUBESHIM_CLIP_PART_MAX (vertices, 16 <= first <= max <= 2^20)
 * replace the two sizes, to measure other schedules. */
#define CLIP_PART_FIRST 512
#define CLIP_PART_MAX 2048
#define CLIP_KICK_VERTICES 1024

static size_t part_size_env(const char *name, size_t fallback)
{
    const char *e = getenv(name);
    char *end;
    unsigned long v = e ? strtoul(e, &end, 10) : 0;
    return e && *e && !*end && v >= 16 && v <= (1ul << 20) ? (size_t)v : fallback;
}

/* The first and the largest part's vertices. */
static void part_sizes(size_t *first, size_t *max)
{
    static size_t f, m;                   /* 0: not read yet */
    if (!f) {
        size_t ff = part_size_env("CUBESHIM_CLIP_PART_FIRST", CLIP_PART_FIRST);
        size_t mm = part_size_env("CUBESHIM_CLIP_PART_MAX", CLIP_PART_MAX);
        m = mm >= ff ? mm : ff;
        f = ff;
    }
    *first = f;
    *max = m;
}

/* The vertices of one primitive of a draw that may go in parts, or 0. */
static unsigned part_prims(const struct cs_emu_prims *g, const struct clip_build *b)
{
    static int parts = -1;
    if (parts < 0) {
        const char *e = getenv("CUBESHIM_CLIP_PARTS");
        parts = !(e && *e == '0');
    }
    /* Unordered, parts regroup the runs: only where neighbours never draw a pixel twice at
     * equal depth (filled polygons; not lines, points, or polygon modes LINE and POINT). */
    bool fill = !b->edge_flags && !b->point_mode;
    unsigned per = g->mode == GL_TRIANGLES && (fill || b->ordered) ? 3 :
                   g->mode == GL_QUADS && (fill || b->ordered) ? 4 :
                   g->mode == GL_LINES && b->ordered ? 2 : g->mode == GL_POINTS && b->ordered ? 1 : 0;
    size_t first, max;
    part_sizes(&first, &max);
    return parts && g->n >= 4 * first ? per : 0;
}

/* The length of part k starting at vertex `at`: whole primitives, doubling from the first
 * part's size (CLIP_PART_FIRST) up to the largest (CLIP_PART_MAX) and halving again towards
 * the end (what is rasterized after the main thread is done is the last part), a short rest
 * joining the part before it. */
static size_t part_length(const struct cs_emu_prims *g, unsigned per, size_t at, unsigned k)
{
    size_t first, max;
    part_sizes(&first, &max);
    size_t left = g->n - at;
    size_t want = first;
    for (unsigned i = 0; i < k && want < max; i++)
        want *= 2;
    if (want > max)
        want = max;
    if (want > left / 2 && left / 2 >= 2 * first)
        want = left / 2;
    want -= want % per;
    return left < want + first ? left : want;
}

/* Whether runs from the cache are kicked too (CUBESHIM_CLIP_KICK_CACHED=1, to measure). */
static bool kick_cached(void)
{
    static int on = -1;
    if (on < 0) {
        const char *e = getenv("CUBESHIM_CLIP_KICK_CACHED");
        on = e && *e == '1';
    }
    return on;
}

static void kick(struct cs_context *c, struct clip_ctx *x, size_t n, bool now)
{
    const struct cs_host *h = c->host;
    x->unkicked += n;
    if ((!now && x->unkicked < CLIP_KICK_VERTICES) || !x->fences || !x->unkicked)
        return;
    x->unkicked = 0;
    h->glDeleteSync(h->glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0));
}

/* Each cube unit's tie bias, from its cube's filters and base level (clip_tie_bias). */
static void set_tie_bias(const struct cs_emu_plan *p, struct clip_build *b)
{
    for (unsigned k = 0; k < b->nunits; k++) {
        const struct cs_texture *t = p->unit[b->unit[k]].cube;
        if (!t) {
            b->tie_bias[k] = clip_tie_bias(0, 0, 0);
            continue;
        }
        int w = 0;
        if (t->nfaces == 6 && t->base_level >= 0 && t->base_level < CS_MAX_LEVELS)
            w = t->img[0][t->base_level].width - 2 * t->img[0][t->base_level].border;
        b->tie_bias[k] = clip_tie_bias(t->min_filter, t->mag_filter, w);
    }
}

static void clip_draw(struct cs_context *c, const struct cs_emu_plan *p,
                      const struct cs_emu_prims *g)
{
    struct clip_ctx *x = clip_of(c);
    if (!x || !reserve(x, g->n, 0)) {
        cs_error_once("oom-clip", "out of memory: the clip backend skips a draw");
        return;
    }
    struct clip_build *b = &x->b;
    b->nunits = 0;
    for (unsigned u = 0; u < CS_EMU_UNITS && b->nunits < CLIP_MAX_UNITS; u++)
        if (p->cube_units & (1u << u))
            b->unit[b->nunits++] = (unsigned char)u;
    set_tie_bias(p, b);
    struct host_state hs;
    read_host_state(c, p, b, &hs);
    /* Without our lighting or texture coordinates, generated vertices need no state of their
     * own: they join the host's runs (fewer host draws). */
    b->cpu_is_host = !hs.cpu_lighting && !hs.sphere_units;
    /* The host's choice for this draw's quadrilaterals (one flag: a draw has one mode). */
    bool quads02 = quads_along_02(x, p, g, &hs) || strip_013_first(x, p, g, &hs);
    unsigned attrs = draw_attrs(p, g, b, &hs);
    unsigned per = part_prims(g, b);
    if (!per) {
        if (!draw_part(c, p, x, g, hs, attrs, quads02) || kick_cached())
            kick(c, x, g->n, false);
        return;
    }
    for (size_t at = 0, k = 0; at < g->n; k++) {
        struct cs_emu_prims part = *g;
        part.v = g->v + at;
        part.n = part_length(g, per, at, (unsigned)k);
        bool cached = draw_part(c, p, x, &part, hs, attrs, quads02);
        if (!cached)
            clip_sched_build(&x->sched);  /* the parts after this one are built too */
        if (!cached || kick_cached())
            kick(c, x, part.n, true);
        at += part.n;
    }
    clip_sched_tail(&x->sched);
}

static void clip_detach_ctx(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    struct clip_ctx *x = *slot;
    if (!x)
        return;
    clip_build_free(&x->b);
    free(x->dir);
    free(x->win);
    free(x->seen);
    clip_emitter_free(&x->emitter);
    clip_cache_free(&x->cache);
    free(x->cls);
    free(x->strict);
    free(x->rep);
    free(x->zero);
    free(x->uniq);
    free(x->tri);
    free(x->wv);
    free(x->mark);
    free(x->lit[0]);
    free(x->lit[1]);
    free(x);
    *slot = NULL;
}

static void clip_attach_ctx(struct cs_context *c)
{
    struct clip_ctx *x = clip_of(c);
    if (x) {
        clip_probe_quads(c, &x->quads);
        clip_sched_attach(&x->sched, c->info.renderer);
        /* GL 3.2 (ARB_sync) in any profile. */
        x->fences = c->host->glFenceSync && c->host->glDeleteSync &&
                    c->info.major * 10 + c->info.minor >= 32;
    }
}

static const struct cs_emu_backend clip_emu = {
    .draw = clip_draw,
    .attach = clip_attach_ctx,
    .detach = clip_detach_ctx,
};

static void clip_attach(struct cs_context *c)
{
    cs_emu_attach(c, &clip_emu);
}

const struct cs_backend cs_backend_clip = {
    .name = "clip",
    .emulates = true,
    .usable = cs_emu_usable,
    .attach = clip_attach,
    .detach = cs_emu_detach,
};
