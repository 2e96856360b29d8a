/* SPDX-License-Identifier: MIT */
/** \file clip_build.c — primitives into runs of host primitives with one face per cube unit; see clip_build.h. */
#include "clip_build.h"

#include "cs_core.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define VFLOATS (sizeof(struct cs_emu_vertex) / sizeof(GLfloat))
_Static_assert(sizeof(struct cs_emu_vertex) % sizeof(GLfloat) == 0, "vertices are floats");

void clip_face_coords(int face, const double d[3], bool centre, GLfloat out[4])
{
    double p[3] = { 0.5, 0.5, 1 };
    if (!centre)
        cs_cube_face_projective_d(face, d, p);
    out[0] = (GLfloat)p[0];
    out[1] = (GLfloat)p[1];
    out[2] = 0;
    out[3] = (GLfloat)p[2];
}

/* EXT 3.8.10: s = (sc/|ma| + 1)/2.  A direction with sc (or tc) exactly 0 over a whole
 * primitive — (s,t) given without r, R from a zero plane — has s exactly 1/2, on the texel
 * boundary of every even-sized face, and GL 1.3 3.8.8's NEAREST "i = floor(u)" takes the
 * upper texel, as the host's cube sampling does.  The host's division s'/q' of our projective
 * coordinates lands within a few ulps either side of 1/2; CLIP_TIE_BIAS (s' or t' raised by
 * 2^-17 q' at a vertex whose sc or tc is 0 within CLIP_TIE_ZERO |ma|, and only there) makes it
 * round as the spec does.  (Within, not exactly: texgen and the texture matrix are computed
 * here in double, where the host's float arithmetic may give an exact 0, e.g. NORMAL_MAP of
 * a rotated axis-aligned normal.)  Elsewhere the coordinates are exact: a bias everywhere
 * would move texel edges by up to 2^-9 texel on a 256-texel face.  And only where that
 * component is 0 at every vertex of the primitive (clip_build::tie_ok): at one vertex alone
 * (a sphere's pole, whose normal has x and z of 1e-17) the exact s is 1/2 at that point only,
 * and the bias, interpolated, moved a texel edge elsewhere in the primitive by up to 2^-17
 * (seeds 3240 3434 36946 50259 78328: NEAREST samples near a pole a texel off).
 * 2^-17 is not always enough: llvmpipe interpolates s'/q' across a large primitive with an
 * error beyond it, and NEAREST then took the lower texel row at t = 1/2 (seeds 34586 48758
 * 63629 63907 64507 94122, a fan across a face).  Where a cube is sampled only with NEAREST
 * texels (MAG_FILTER NEAREST, MIN_FILTER NEAREST or NEAREST_MIPMAP_*), the exact s = 1/2 may
 * move by anything under half a texel of every level without changing which texel it takes:
 * there the bias is a quarter texel of the base level.  LINEAR weights would move with it, so
 * with any LINEAR filter the bias stays 2^-17 (clip_tie_bias).
 * A component also counts as 0 over a primitive when at every vertex it is within
 * CLIP_TIE_TINY (2^-48) of the primitive's largest component (clip_build.c, tiny_axes), though
 * at some vertex it is not within CLIP_TIE_ZERO of that vertex's own: a direction that nearly
 * vanishes there, e.g. a sphere's equator under NORMAL_MAP on T with S and R the current
 * -1.5e-32 and 6.1e-17 (its pole's normal), where r is the major axis.  llvmpipe computes
 * s = sc * (0.5/|ma|) + 0.5 per fragment in float (gallivm lp_build_cube_lookup), which is
 * 1/2 exactly whenever |sc| <= 2^-25 |ma| (measured, NEAREST 8x8, |ma| = 1: sc = -2^-25
 * samples the upper texel, one ulp beyond it the lower): with such a component, everywhere
 * but where |ma| < 2^-23 of the largest component, a sliver far under the 1/256-pixel grid of
 * any primitive under 2^12 pixels.  The exact s there is a hair below 1/2 (on -Y, tc = -r),
 * where the host's division s'/q' of our coordinates rounds to either texel (seed 15008: 26
 * pixels a texel row off on +-Y before).  The bias still goes only to the vertices within
 * CLIP_TIE_ZERO of their |ma| (face_coords). */
#define CLIP_TIE_BIAS (1.0 / 131072.0)
#define CLIP_TIE_ZERO (1.0 / 1048576.0)
#define CLIP_TIE_TINY (1.0 / 281474976710656.0)
/* CLIP_TIE_NEAR: with NEAREST texels only, sc (tc) small beside |ma| at every vertex, of one
 * sign, though not zero: its exact s lies within a quarter texel of 1/2, on sc's side, but
 * s' = (sc + |ma|)/2 carries sc in its last bits when |ma| is large, and the host's division
 * s'/q' of our coordinates falls on either texel (seed 79132 of generator 1: a near-singular
 * modelview made REFLECTION_MAP's x up to 1e7 beside T and R of 0.47 and 0.83, 42 pixels
 * of the other texel).  The quarter-texel bias then goes to sc's side, up where the host's
 * s is 1/2 exactly (|sc| <= 2^-25 |ma|, measured: CLIP_TIE_HOST_HALF): the same texel as
 * the spec's and the host's (clip_build.c, near_axes, face_coords). */
#define CLIP_TIE_HOST_HALF (1.0 / 33554432.0)

double clip_tie_bias(GLenum min_filter, GLenum mag_filter, int width)
{
    bool nearest = mag_filter == GL_NEAREST &&
                   (min_filter == GL_NEAREST || min_filter == GL_NEAREST_MIPMAP_NEAREST ||
                    min_filter == GL_NEAREST_MIPMAP_LINEAR);
    if (!nearest || width <= 0)
        return CLIP_TIE_BIAS;
    double quarter = 0.25 / width;
    return quarter > CLIP_TIE_BIAS ? quarter : CLIP_TIE_BIAS;
}

/* The axes j (bit j) of direction x whose component is 0 within CLIP_TIE_ZERO of its largest
 * one: where a tie bias may apply (face_coords tests each vertex against its face's |ma|). */
static inline float max_mag(float a, float b)
{
    return a > b || b != b ? a : b;       /* fmaxf without the call (-O2 does not inline it) */
}

static inline unsigned char zero_axes(const float x[3])
{
    float m = max_mag(fabsf(x[0]), max_mag(fabsf(x[1]), fabsf(x[2])));
    unsigned char z = 0;
    for (int j = 0; j < 3; j++)
        if (fabsf(x[j]) <= (float)CLIP_TIE_ZERO * m)
            z |= (unsigned char)(1u << j);
    return z;
}

/* The sc (tc) axes of row s' (t') of a face's matrix: in that row, not in q'.  Bit j: axis j. */
static void tie_axes(const double m[16], unsigned char tie[2])
{
    for (int row = 0; row < 2; row++) {
        tie[row] = 0;
        for (int j = 0; j < 3; j++)
            if (m[4 * j + row] != 0 && m[4 * j + 3] == 0)
                tie[row] |= (unsigned char)(1u << j);
    }
}

/* CLIP_TIE_NEAR's bias of row value v (s' or t') of direction component dj, for face q:
 * towards sc's side, or up where the host's s = sc (0.5/|ma|) + 0.5 is 1/2 exactly.  (Out of
 * line: face_coords stays small enough to inline where the common primitives are put.) */
static __attribute__((noinline)) double near_bias(double v, double q, double dj, double bias)
{
    if (!(fabs(dj) <= 2 * bias * fabs(q)))
        return v;
    double sc = 2 * v - q;
    return v + (sc < 0 && -sc > CLIP_TIE_HOST_HALF * fabs(q) ? -bias : bias) * q;
}

static inline __attribute__((always_inline)) void
face_coords(const double m[16], const unsigned char axes[2], unsigned ok, double bias,
            const double d[3], bool centre, GLfloat out[4])
{
    if (centre) {
        out[0] = out[1] = 0.5f;
        out[2] = 0;
        out[3] = 1;
        return;
    }
    double q = m[3] * d[0] + m[7] * d[1] + m[11] * d[2];
    for (int row = 0; row < 2; row++) {
        double v = m[row] * d[0] + m[4 + row] * d[1] + m[8 + row] * d[2];
        unsigned t = axes[row] & ok & 7u, near = axes[row] & ok >> 4;
        if (near == 1u || near == 2u || near == 4u)       /* small beside |ma| (CLIP_TIE_NEAR) */
            v = near_bias(v, q, d[near == 1u ? 0 : near == 2u ? 1 : 2], bias);
        else if (t == 1u || t == 2u || t == 4u) {     /* a face's matrix: one axis (j = 0, 1, 2) */
            if (fabs(d[t == 1u ? 0 : t == 2u ? 1 : 2]) <= CLIP_TIE_ZERO * fabs(q))
                v += bias * q;
        } else {
            for (unsigned j = 0; t >> j; j++)
                if ((t >> j & 1u) && fabs(d[j]) <= CLIP_TIE_ZERO * fabs(q))
                    v += bias * q;
        }
        out[row] = (GLfloat)v;
    }
    out[2] = 0;
    out[3] = (GLfloat)q;
}


/* ------------------------------------------------------------------------------------------ */
/* Runs */

static bool grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return true;
    size_t n = *cap ? *cap : 64;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * elem);
    if (!q)
        return false;
    *p = q;
    *cap = n;
    return true;
}

void clip_build_free(struct clip_build *b)
{
    for (size_t i = 0; i < b->npool; i++) {
        free(b->pool[i].v);
        free(b->pool[i].back);
        free(b->pool[i].first);
        free(b->pool[i].count);
    }
    free(b->pool);
    free(b->gen);
    free(b->gen_win);
    free(b->sv);
    free(b->used);
    free(b->exact);
    free(b->bend_line);
    free(b->memo);
    free(b->edge_memo);
    clip_split_free(&b->split);
    memset(b, 0, sizeof *b);
}

/* Is run r the run of this kind, mode, facing and faces? */
static inline bool run_is(const struct clip_run *r, int kind, GLenum mode, unsigned char facing,
                          const signed char *face, unsigned nunits)
{
    if (r->kind != kind || r->mode != mode || r->facing != facing)
        return false;
    for (unsigned k = 0; k < nunits; k++)
        if (r->face[k] != face[k])
            return false;
    return true;
}

/* The slot of clip_build::slot for that key (a hash: the slot only points at a run to try). */
static inline unsigned run_slot(int kind, GLenum mode, unsigned char facing,
                                const signed char *face, unsigned nunits)
{
    uint32_t h = ((uint32_t)kind * 16u + (uint32_t)mode) * 2u + facing;
    for (unsigned k = 0; k < nunits; k++)
        h = h * 8u + (uint32_t)(face[k] + 1);
    return (h * 2654435761u) >> (32 - CLIP_RUN_SLOT_BITS);
}

/* The run new vertices of this kind (CLIP_HOST when cpu_is_host), mode and faces go to when
 * the last one does not match: unless the order must be kept, any earlier one that matches
 * (unordered, a key has one run, which the slot of its hash usually names), else a new one. */
static struct clip_run *find_run(struct clip_build *b, int kind, GLenum mode,
                                 const signed char *face)
{
    unsigned slot = run_slot(kind, mode, b->facing, face, b->nunits);
    if (!b->ordered) {
        size_t at = b->slot[slot];
        if (at < b->nrun && run_is(&b->run[at], kind, mode, b->facing, face, b->nunits))
            return b->last = &b->run[at];
    }
    for (size_t i = b->nrun; i-- > 0;) {
        struct clip_run *r = &b->run[i];
        if (run_is(r, kind, mode, b->facing, face, b->nunits)) {
            b->slot[slot] = (uint16_t)(i < UINT16_MAX ? i : UINT16_MAX);
            return b->last = r;
        }
        if (b->ordered)
            break;
    }
    if (b->nrun == b->npool) {
        size_t cap = b->npool;
        if (!grow((void **)&b->pool, &cap, b->npool + 1, sizeof *b->pool))
            return NULL;
        memset(b->pool + b->npool, 0, (cap - b->npool) * sizeof *b->pool);
        b->npool = cap;
    }
    b->run = b->pool;
    struct clip_run *r = &b->run[b->nrun++];
    r->kind = (unsigned char)kind;
    r->facing = b->facing;
    r->mode = mode;
    memset(r->face, 0, sizeof r->face);
    memcpy(r->face, face, b->nunits);
    for (unsigned k = 0; k < b->nunits; k++) {
        cs_cube_face_projective_matrix_d(face[k], r->proj[k]);
        tie_axes(r->proj[k], r->tie[k]);
    }
    r->n = 0;
    r->nstrip = 0;
    b->any_cpu |= kind == CLIP_CPU;
    b->slot[slot] = (uint16_t)(b->nrun - 1 < UINT16_MAX ? b->nrun - 1 : UINT16_MAX);
    return b->last = r;
}

/* The run new vertices of this kind, mode and faces go to: the last one if it matches (the
 * usual case, without a call), else find_run's. */
static inline __attribute__((always_inline)) struct clip_run *
get_run(struct clip_build *b, int kind, GLenum mode, const signed char *face)
{
    if (b->cpu_is_host)
        kind = CLIP_HOST;                 /* nothing of ours to set: one draw per face */
    struct clip_run *last = b->last;
    if (last && run_is(last, kind, mode, b->facing, face, b->nunits))
        return last;
    return find_run(b, kind, mode, face);
}

/* Does triangle a, b, c face the viewer (clip_draw::win)?  Unknown (no window positions, a
 * vertex behind the eye) counts as facing. */
static inline __attribute__((always_inline)) unsigned char
facing(const struct clip_draw *d, size_t a, size_t b, size_t c)
{
    if (!d->win)
        return 1;
    const float *p = d->win + 2 * a, *q = d->win + 2 * b, *r = d->win + 2 * c;
    float area = (q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]);
    if (area != area)
        return 1;
    return (area > 0) == d->front_ccw;
}

static struct cs_emu_vertex *run_push(struct clip_run *r, bool back)
{
    if (!grow((void **)&r->v, &r->cap, r->n + 1, sizeof *r->v))
        return NULL;
    if (back && !grow((void **)&r->back, &r->cap_back, r->n + 1, sizeof *r->back))
        return NULL;
    return &r->v[r->n++];
}

/* ------------------------------------------------------------------------------------------ */
/* Vertices */

static const float *vdir(const struct clip_build *b, const struct clip_draw *d, size_t i)
{
    return d->dir + 3 * b->nunits * i;
}

uint32_t clip_zero_bits(unsigned nunits, const float *dir)
{
    uint32_t z = 0;
    for (unsigned k = 0; k < nunits; k++, dir += 3) {
        uint32_t all = dir[0] == 0 && dir[1] == 0 && dir[2] == 0;
        z |= ((uint32_t)zero_axes(dir) | all << 3) << (4 * k);
    }
    return z;
}

/* clip_zero_bits of vertex i's directions (clip_draw::zero, or computed). */
static inline uint32_t vzero(const struct clip_build *b, const struct clip_draw *d, size_t i)
{
    return d->zero ? d->zero[i] : clip_zero_bits(b->nunits, vdir(b, d, i));
}

/* Is unit k's direction zero at every one of these vertices? */
static bool all_zero(const struct clip_build *b, const struct clip_draw *d, const size_t *idx,
                     unsigned n, unsigned k)
{
    for (unsigned i = 0; i < n; i++)
        if (!(vzero(b, d, idx[i]) >> (4 * k + 3) & 1u))
            return false;
    return true;
}

/* Of the axes in `cand` (clip_zero_bits' layout, axis bits only), those whose component is
 * within CLIP_TIE_TINY of the primitive's largest component (over all its vertices and axes)
 * at every vertex of idx[0..n-1] (first..first+n-1 when idx is NULL).  See CLIP_TIE_TINY. */
static uint32_t tiny_axes(const struct clip_build *b, const struct clip_draw *d, const size_t *idx,
                          size_t first, size_t n, uint32_t cand)
{
    uint32_t tiny = 0;
    for (unsigned k = 0; k < b->nunits; k++) {
        unsigned c = cand >> (4 * k) & 7u;
        if (!c)
            continue;
        float big = 0, comp[3] = { 0, 0, 0 };
        for (size_t i = 0; i < n; i++) {
            const float *x = vdir(b, d, idx ? idx[i] : first + i) + 3 * k;
            for (int j = 0; j < 3; j++) {
                big = max_mag(big, fabsf(x[j]));
                comp[j] = max_mag(comp[j], fabsf(x[j]));
            }
        }
        for (int j = 0; j < 3; j++)
            if ((c >> j & 1u) && comp[j] <= (float)CLIP_TIE_TINY * big)
                tiny |= 1u << (4 * k + (unsigned)j);
    }
    return tiny;
}

/* What of the axes counts as zero over a primitive (clip_build::tie_ok, in clip_zero_bits'
 * layout): the bits zero at every vertex (all-zero directions too), and the axes zero at some
 * vertex that tiny_axes finds tiny at all (an axis tiny at every vertex is zero at the one of
 * the largest component, so no other axis can be). */
static uint32_t tie_zero(const struct clip_build *b, const struct clip_draw *d, const size_t *idx,
                         size_t first, size_t n)
{
    uint32_t all = UINT32_MAX, some = 0;
    for (size_t i = 0; i < n; i++) {
        uint32_t z = vzero(b, d, idx ? idx[i] : first + i);
        all &= z;
        some |= z;
    }
    uint32_t cand = some & ~all & 0x77777777u;
    return cand ? all | tiny_axes(b, d, idx, first, n, cand) : all;
}

/* Of unit k's axes not in `zero`, those small beside |ma| over the primitive (CLIP_TIE_NEAR):
 * with NEAREST texels only (a quarter-texel bias), at every vertex within a quarter of
 * 2 bias of the vertex's largest component (its pieces' corners, interpolations of them, may
 * have a smaller one), and of one sign at all (so of one side of s = 1/2 on each face). */
static __attribute__((noinline)) unsigned
near_axes(const struct clip_build *b, const struct clip_draw *d, const size_t *idx, size_t first,
          size_t n, unsigned k, unsigned zero)
{
    float lim = (float)(0.5 * b->tie_bias[k]);
    unsigned cand = 7u & ~zero, pos = 0, neg = 0;
    for (size_t i = 0; i < n && cand; i++) {
        const float *x = vdir(b, d, idx ? idx[i] : first + i) + 3 * k;
        float m = max_mag(fabsf(x[0]), max_mag(fabsf(x[1]), fabsf(x[2])));
        for (unsigned j = 0; j < 3; j++) {
            if (!(cand >> j & 1u))
                continue;
            if (!(fabsf(x[j]) <= lim * m))
                cand &= ~(1u << j);
            else if (x[j] > 0)
                pos |= 1u << j;
            else if (x[j] < 0)
                neg |= 1u << j;
        }
    }
    return cand & ~(pos & neg);
}

/* clip_build::tie_ok for the primitive about to be put: of vertices idx[0..n-1], or
 * first..first+n-1 when idx is NULL, per unit the axes zero over it (tie_zero) and, in bits
 * 4-6, those small beside |ma| (near_axes); zero's all-zero bit into *zero when given. */
static inline __attribute__((always_inline)) void
set_tie_ok_zero(struct clip_build *b, const struct clip_draw *d, const size_t *idx,
                            size_t first, size_t n, uint32_t *zero)
{
    uint32_t ok = tie_zero(b, d, idx, first, n);
    for (unsigned k = 0; k < b->nunits; k++) {
        unsigned z = ok >> (4 * k) & 7u;
        b->tie_ok[k] = (unsigned char)(b->tie_bias[k] > CLIP_TIE_BIAS
                                           ? z | near_axes(b, d, idx, first, n, k, z) << 4 : z);
    }
    if (zero)
        *zero = ok;
}

static void set_tie_ok(struct clip_build *b, const struct clip_draw *d, const size_t *idx,
                       size_t first, size_t n)
{
    set_tie_ok_zero(b, d, idx, first, n, NULL);
}

/* What of a vertex a run sends (clip_emit reads no other field of a run's vertices): the
 * leading floats up to the edge flag (position, normal, colours, fog, edge: one cache line of
 * the record), and the coordinates of the units whose coordinates are sent (the cube units'
 * are the face coordinates, written by the caller or copied with `cube`).  Copying only these
 * spares the 192-byte record's other 128 bytes, every unit's coordinates. */
static inline __attribute__((always_inline)) void
copy_sent(const struct clip_build *b, const struct clip_draw *d, struct cs_emu_vertex *o,
          const struct cs_emu_vertex *v, bool cube)
{
    memcpy(o, v, offsetof(struct cs_emu_vertex, tex));
    for (unsigned u = 0; d->units_used >> u; u++)
        if (d->units_used & (1u << u))
            memcpy(o->tex[u], v->tex[u], sizeof o->tex[u]);
    if (cube && b->nunits == 1)         /* (inlined: the usual single cube unit, no loop) */
        memcpy(o->tex[b->unit[0]], v->tex[b->unit[0]], sizeof o->tex[0]);
    else if (cube)
        for (unsigned k = 0; k < b->nunits; k++)
            memcpy(o->tex[b->unit[k]], v->tex[b->unit[k]], sizeof o->tex[0]);
}

struct clip_memo {
    uint32_t stamp;
    signed char face;
    bool centre;
    unsigned char tie_ok;
    GLfloat tex[4];
};

/* Original vertex i into *o, with run r's face coordinates.  With one cube unit, a vertex
 * whose representative (clip_draw::rep) was put with the same face and centre rule before in
 * this draw takes the coordinates computed then: the same function of the same values. */
static inline __attribute__((always_inline)) void
put_orig_inline(const struct clip_build *b, const struct clip_draw *d, const struct clip_run *r,
                struct cs_emu_vertex *o, size_t i, const bool *centre, int edge)
{
    copy_sent(b, d, o, &d->v[i], false);
    if (b->memo_live) {
        struct clip_memo *m = &b->memo[d->rep[i]];
        GLfloat *t = o->tex[b->unit[0]];
        unsigned char ok = b->tie_ok[0];
        if (m->stamp == b->memo_stamp && m->face == r->face[0] && m->centre == centre[0] &&
            m->tie_ok == ok) {
            memcpy(t, m->tex, sizeof m->tex);
        } else {
            const float *x = vdir(b, d, i);
            double dd[3] = { x[0], x[1], x[2] };
            face_coords(r->proj[0], r->tie[0], ok, b->tie_bias[0], dd, centre[0], t);
            *m = (struct clip_memo){ b->memo_stamp, r->face[0], centre[0], ok,
                                     { t[0], t[1], t[2], t[3] } };
        }
        if (edge >= 0)
            o->edge = (GLfloat)edge;
        return;
    }
    const float *x = vdir(b, d, i);
    for (unsigned k = 0; k < b->nunits; k++, x += 3) {
        double dd[3] = { x[0], x[1], x[2] };
        face_coords(r->proj[k], r->tie[k], b->tie_ok[k], b->tie_bias[k], dd, centre[k],
                    o->tex[b->unit[k]]);
    }
    if (edge >= 0)
        o->edge = (GLfloat)edge;
}

static void put_orig(const struct clip_build *b, const struct clip_draw *d,
                     const struct clip_run *r, struct cs_emu_vertex *o, size_t i,
                     const bool *centre, int edge)
{
    put_orig_inline(b, d, r, o, i, centre, edge);
}

/* Emit original vertex i into run r, with r's face coordinates. */
static bool push_orig(struct clip_build *b, const struct clip_draw *d, struct clip_run *r,
                      size_t i, const bool *centre, int edge)
{
    struct cs_emu_vertex *o = run_push(r, false);
    if (!o)
        return false;
    put_orig(b, d, r, o, i, centre, edge);
    return true;
}

static void set_colors(struct cs_emu_vertex *o, const struct clip_lit *l)
{
    memcpy(o->color, l->color, sizeof o->color);
    memcpy(o->secondary, l->secondary, sizeof o->secondary);
}

/* A piece corner's window position for zero_area, computed once per split vertex (a corner
 * is in several fan triangles and often in several pieces): state 0 not yet, 1 in *p, 2 outside the view volume. */
struct clip_corner_win {
    double p[2];
    unsigned char state;
};

/* A split vertex of the triangle being built, what of it does not depend on the piece (every
 * piece that has it as a corner takes it): its attributes and colours (front, back), its
 * directions and its window position (zero_area). */
struct clip_split_vertex {
    uint32_t stamp;                   /* of the triangle (clip_build::sv_stamp) */
    struct cs_emu_vertex v, back;
    double dir[CLIP_MAX_UNITS][3];
    struct clip_corner_win win;
};

/* A generated vertex, first part: the recipe over the triangle's vertices tri[0..2] applied to
 * every attribute but the face coordinates, the directions interpolated, the colours from the
 * interpolated lit colours (or, flat, from the provoking vertex prov); the back colours into
 * *back when two-sided (which gen_faces completes).  The edge flag is the caller's. */
static void gen_attrs(const struct clip_build *b, const struct clip_draw *d, const size_t tri[3],
                      const struct clip_recipe *rc, size_t prov, struct cs_emu_vertex *o,
                      struct cs_emu_vertex *back, double dir[][3])
{
    if (rc->kind == CLIP_V_ORIG) {
        *o = d->v[tri[rc->a]];
    } else {
        /* Position to fog (the first floats), then the coordinates of the units drawn. */
        const float *src[3];
        for (int k = 0; k < 3; k++)
            src[k] = (const float *)&d->v[tri[k]];
        size_t lead = d->lead_floats ? d->lead_floats : offsetof(struct cs_emu_vertex, edge) / sizeof(float);
        clip_recipe_apply(rc, src, lead, (float *)o);
        for (unsigned u = 0; d->units_used >> u; u++)
            if (d->units_used & (1u << u)) {
                const float *t[3] = { d->v[tri[0]].tex[u], d->v[tri[1]].tex[u], d->v[tri[2]].tex[u] };
                clip_recipe_apply(rc, t, 4, o->tex[u]);
            }
    }
    for (unsigned k = 0; k < b->nunits; k++) {
        const float *ds[3] = { vdir(b, d, tri[0]) + 3 * k, vdir(b, d, tri[1]) + 3 * k,
                               vdir(b, d, tri[2]) + 3 * k };
        clip_recipe_apply_d(rc, ds, 3, dir[k]);
    }
    for (int side = 0; side < 1 + (back != NULL); side++) {
        const struct clip_lit *lit = side ? d->lit_back : d->lit_front;
        struct cs_emu_vertex *t = side ? back : o;
        if (side)
            copy_sent(b, d, t, o, false);
        if (b->flat) {
            const struct cs_emu_vertex *pv = &d->v[prov];
            if (lit)
                set_colors(t, &lit[prov]);
            else
                set_colors(t, &(struct clip_lit){ { pv->color[0], pv->color[1], pv->color[2],
                                                    pv->color[3] },
                                                  { pv->secondary[0], pv->secondary[1],
                                                    pv->secondary[2] } });
        } else if (lit) {
            const float *ls[3] = { (const float *)&lit[tri[0]], (const float *)&lit[tri[1]],
                                   (const float *)&lit[tri[2]] };
            struct clip_lit l;
            clip_recipe_apply(rc, ls, sizeof l / sizeof(float), (float *)&l);
            set_colors(t, &l);
        }
    }
}

/* Second part: the face coordinates of run r's faces from the directions, into *o (and *back). */
static inline __attribute__((always_inline)) void
gen_faces(const struct clip_build *b, const struct clip_run *r, double dir[][3],
          const bool *centre, struct cs_emu_vertex *o, struct cs_emu_vertex *back)
{
    for (unsigned k = 0; k < b->nunits; k++) {
        GLfloat *t = o->tex[b->unit[k]];
        face_coords(r->proj[k], r->tie[k], b->tie_ok[k], b->tie_bias[k], dir[k], centre[k], t);
        if (back)
            memcpy(back->tex[b->unit[k]], t, sizeof o->tex[0]);
    }
}

/* A generated vertex whole (both parts), for run r. */
static void gen_vertex(const struct clip_build *b, const struct clip_draw *d,
                       const struct clip_run *r, const size_t tri[3],
                       const struct clip_recipe *rc, const bool *centre, size_t prov,
                       struct cs_emu_vertex *o, struct cs_emu_vertex *back)
{
    double dir[CLIP_MAX_UNITS][3];
    gen_attrs(b, d, tri, rc, prov, o, back, dir);
    gen_faces(b, r, dir, centre, o, back);
}

/* Room in run r for n more vertices (and back colours). */
static inline __attribute__((always_inline)) bool
run_reserve(struct clip_run *r, size_t n, bool back)
{
    return grow((void **)&r->v, &r->cap, r->n + n, sizeof *r->v) &&
           (!back || grow((void **)&r->back, &r->cap_back, r->n + n, sizeof *r->back));
}

/* Put a copy of a generated vertex (and its back colours) into run r (room reserved), with
 * edge flag edge. */
static inline __attribute__((always_inline)) void
put_copy(const struct clip_build *b, const struct clip_draw *d, struct clip_run *r,
         const struct cs_emu_vertex *v, const struct cs_emu_vertex *back, float edge)
{
    struct cs_emu_vertex *o = &r->v[r->n];
    copy_sent(b, d, o, v, true);
    o->edge = edge;
    if (back) {
        copy_sent(b, d, &r->back[r->n], back, true);
        r->back[r->n].edge = edge;
    }
    r->n++;
}

/* Push a copy of a generated vertex (and its back colours) into run r, with edge flag edge. */
static bool push_copy(const struct clip_build *b, const struct clip_draw *d, struct clip_run *r,
                      const struct cs_emu_vertex *v, const struct cs_emu_vertex *back, float edge)
{
    if (!run_reserve(r, 1, back != NULL))
        return false;
    put_copy(b, d, r, v, back, edge);
    return true;
}

static bool push_gen(struct clip_build *b, const struct clip_draw *d, struct clip_run *r,
                     const size_t tri[3], const struct clip_recipe *rc, const bool *centre,
                     float edge, size_t prov)
{
    struct cs_emu_vertex v, bk;
    bool back = d->lit_back != NULL;
    gen_vertex(b, d, r, tri, rc, centre, prov, &v, back ? &bk : NULL);
    return push_copy(b, d, r, &v, back ? &bk : NULL, edge);
}

/* ------------------------------------------------------------------------------------------ */
/* Triangles, segments, points */

/* Does a primitive with these vertex classes need no split, and with which faces?  When every
 * vertex lies strictly inside the same face per unit, so does the whole primitive (the regions
 * are convex); when no plane is crossed at all, no point of it changes face either (ties on
 * the boundary go by core's rule).  Either way nothing is created on its edges, which is what
 * the splitter of a neighbour assumes (clip_split.h). */
static bool uniform(const struct clip_build *b, const struct clip_vclass *c, size_t n,
                    signed char face[CLIP_MAX_UNITS])
{
    bool strict = true;
    for (unsigned k = 0; k < b->nunits && strict; k++) {
        int f = clip_strict_face(&c[0], k);
        for (size_t i = 1; i < n && f >= 0; i++)
            if (clip_strict_face(&c[i], k) != f)
                f = -1;
        strict = f >= 0;
        face[k] = (signed char)f;
    }
    return strict || clip_uniform_faces(c, n, b->nunits, face);
}

/* The same for vertices first..first+n-1, using the per-vertex strict faces when given. */
static bool uniform_range(const struct clip_build *b, const struct clip_draw *d, size_t first,
                          size_t n, signed char face[CLIP_MAX_UNITS])
{
    if (d->strict) {
        uint32_t t = d->strict[first];
        bool same = t != 0;
        for (size_t i = first + 1; i < first + n && same; i++)
            same = d->strict[i] == t;
        if (same) {
            for (unsigned k = 0; k < b->nunits; k++)
                face[k] = (signed char)((t >> (3 * k) & 7u) - 1);
            return true;
        }
    }
    return uniform(b, d->cls + first, n, face);
}

/* uniform() for three vertices given by index: the per-vertex strict faces first (one
 * comparison when all three lie strictly inside the same faces, the common case). */
static bool uniform_tri(const struct clip_build *b, const struct clip_draw *d, const size_t tri[3],
                        signed char face[CLIP_MAX_UNITS])
{
    if (d->strict) {
        uint32_t t = d->strict[tri[0]];
        if (t && d->strict[tri[1]] == t && d->strict[tri[2]] == t) {
            for (unsigned k = 0; k < b->nunits; k++)
                face[k] = (signed char)((t >> (3 * k) & 7u) - 1);
            return true;
        }
    }
    struct clip_vclass c[3] = { d->cls[tri[0]], d->cls[tri[1]], d->cls[tri[2]] };
    return uniform(b, c, 3, face);
}

/* ------------------------------------------------------------------------------------------ */
/* Points on a triangle's own edges
 *
 * The host rasterizes from window positions rounded to its subpixel grid, so a point P that
 * the split puts on the triangle's edge A-B lands up to half a grid step off the line A-B, and
 * a pixel centre in the sliver between A-B and A-P-B is covered by the pieces but not by the
 * triangle, or the reverse: the emulation would not be watertight ("the pixels covered equal
 * those covered natively").  So P is moved along the edge, a grid step at a time, to the
 * nearest place whose slivers hold no pixel centre.  The move depends on the edge's own data
 * only (its endpoints in canonical order and its points), so a neighbour sharing the edge
 * moves its points identically; the face boundary moves by a few 1/256 of a pixel. */

/* Clip coordinates of an object-space point (GL 1.3 2.10: clip = P M obj). */
static inline __attribute__((always_inline)) void
to_clip(const struct clip_window *w, const float obj[4], double c[4])
{
    for (int r = 0; r < 4; r++)
        c[r] = w->mvp[r] * obj[0] + w->mvp[4 + r] * obj[1] + w->mvp[8 + r] * obj[2] +
               w->mvp[12 + r] * obj[3];
}

/* Window position of clip coordinates, in grid units (not rounded). */
static void clip_to_grid(const struct clip_window *w, const double c[4], double out[2])
{
    out[0] = ((c[0] / c[3] + 1) * 0.5 * w->viewport[2] + w->viewport[0]) * w->snap;
    out[1] = ((c[1] / c[3] + 1) * 0.5 * w->viewport[3] + w->viewport[1]) * w->snap;
}

/* Window position of clip coordinates, unrounded; false behind the eye. */
static bool clip_to_point(const struct clip_window *w, const double c[4], double out[2])
{
    if (!(c[3] > 0))
        return false;
    clip_to_grid(w, c, out);
    out[0] /= w->snap;
    out[1] /= w->snap;
    return true;
}

/* Window position of clip coordinates, rounded to the host's grid. */
static inline __attribute__((always_inline)) void
clip_to_window(const struct clip_window *w, const double c[4], double out[2])
{
    clip_to_grid(w, c, out);
    out[0] = nearbyint(out[0]) / w->snap;
    out[1] = nearbyint(out[1]) / w->snap;
}

/* Window position of an object-space point, rounded to the host's grid; false when the point
 * is outside the view volume (the host clips there, see visible_part). */
static bool to_window(const struct clip_window *w, const float obj[4], double out[2])
{
    double c[4];
    to_clip(w, obj, c);
    if (!(c[3] > 0) || fabs(c[0]) > c[3] || fabs(c[1]) > c[3] || fabs(c[2]) > c[3])
        return false;
    clip_to_window(w, c, out);
    return true;
}

/* The part u in [lo, hi] of the edge pa + u (pb - pa) inside the view volume (GL 1.3 2.11:
 * "-wc <= xc <= wc, -wc <= yc <= wc, -wc <= zc <= wc"), and the window positions of its ends,
 * where the host's clipper cuts the edge (llvmpipe and softpipe clip every plane, no guard
 * band): the triangle's edge the host rasterizes runs between those points.  The host
 * computes them in float from the triangle's vertices, a piece's from the piece's: the same
 * point up to float rounding, so the same on the 1/256 grid but at a rounding boundary.
 * False when no part is inside. */
static bool visible_part(const struct clip_window *w, const float *pa, const float *pb,
                         double *lo, double *hi, double A[2], double B[2])
{
    double ca[4], cb[4];
    to_clip(w, pa, ca);
    to_clip(w, pb, cb);
    *lo = 0;
    *hi = 1;
    for (int plane = 0; plane < 6; plane++) {
        int axis = plane / 2;
        double sign = plane & 1 ? -1 : 1;
        double da = ca[3] + sign * ca[axis], db = cb[3] + sign * cb[axis];
        if (da < 0 && db < 0)
            return false;
        if (da < 0)
            *lo = fmax(*lo, da / (da - db));
        else if (db < 0)
            *hi = fmin(*hi, da / (da - db));
    }
    if (!(*lo < *hi))
        return false;
    double c[4];
    for (int r = 0; r < 4; r++)
        c[r] = ca[r] + *lo * (cb[r] - ca[r]);
    clip_to_window(w, c, A);
    for (int r = 0; r < 4; r++)
        c[r] = ca[r] + *hi * (cb[r] - ca[r]);
    clip_to_window(w, c, B);
    return true;
}

/* Side of c from the line through p, q, as the host's rasterizer evaluates it: p, q on the
 * 1/snap grid and c a pixel centre (on it too), so in grid units the edge function is an
 * integer, computed exactly in double (|values| < 2^26): 0 only on the line itself. */
static double side(const double p[2], const double q[2], double cx, double cy, double snap)
{
    double ex = (q[0] - p[0]) * snap, ey = (q[1] - p[1]) * snap;
    return ex * (cy - p[1]) * snap - ey * (cx - p[0]) * snap;
}

/* Is a pixel centre on different sides of the line a-b and of the segment q1-q2 (a piece's
 * part of it, given in the same direction), or exactly on either (where the host's tie rule
 * decides), over q1-q2?  Exact (side()): a centre 1e-5 px from a-b has a firm side, and a
 * margin there made every placement fail (regress/clip-edge-point-exact-side).
 * sliver_count counts such centres, up to `limit`, the first found into C when given.  With
 * vp (x0, y0, x1, y1), a-b is a face boundary (bend_boundaries): only the centres in the
 * viewport's columns count, and a centre exactly on a-b does not (the host's float
 * interpolation picks a face there, nothing clip can follow: either is the spec's). */
static inline __attribute__((always_inline)) int
sliver_count(const double a[2], const double b[2], const double q1[2], const double q2[2],
             double snap, const double *vp, int limit, double C[2])
{
    int found = 0;
    const double margin = 1.0 / 4096;
    double fx = q2[0] - q1[0], fy = q2[1] - q1[1];
    if (fx == 0 && fy == 0)
        return 0;
    /* q1-q2 on the line a-b itself (grid points exactly on it): the host's edge function of
     * the part is a positive multiple of the line's, so every centre, one on the line too,
     * gets the same side and the same tie (seed 1136: a centre exactly on a strip's shared
     * edge, which only a point exactly on the line leaves as the host covers it). */
    if (side(a, b, q1[0], q1[1], snap) == 0 && side(a, b, q2[0], q2[1], snap) == 0 &&
        (b[0] - a[0]) * fx + (b[1] - a[1]) * fy > 0)
        return 0;
    bool xmajor = fabs(fx) >= fabs(fy);
    int major = xmajor ? 0 : 1;
    double lo = fmin(q1[major], q2[major]), hi = fmax(q1[major], q2[major]);
    if (vp) {                             /* only the centres in the viewport's columns */
        lo = fmax(lo, vp[major]);
        hi = fmin(hi, vp[2 + major]);
    }
    /* A quick reject per column: where both lines pass farther than `clear` from every pixel
     * centre of the column, on the same side of all of them, no centre is between them or on
     * either, and the exact test below would find none.  Only when both lines go the same way
     * along the major axis (then "the same side" has the same sign for both). */
    const double clear = 1.0 / 1024;
    double ab_major = b[major] - a[major], ab_minor = b[1 - major] - a[1 - major];
    double f_major = xmajor ? fx : fy, f_minor = xmajor ? fy : fx;
    /* (Window coordinates: within 2^20 of 0, where the slopes below differ from the
     * divisions by far less than `clear`, and floor and ceil by conversion are exact.) */
    bool quick = ab_major != 0 && (ab_major > 0) == (f_major > 0) &&
                 fmax(fabs(lo), fabs(hi)) < 1048576 && fabs(a[1 - major]) < 1048576 &&
                 fabs(q1[1 - major]) < 1048576;
    double f_slope = f_minor / f_major, ab_slope = ab_minor / ab_major;
    for (double m = ceil(lo - 0.5) + 0.5; m <= hi; m += 1) {
        if (quick) {
            double y = q1[1 - major] + (m - q1[major]) * f_slope;
            double on_ab = a[1 - major] + (m - a[major]) * ab_slope;
            double y0 = (y < on_ab ? y : on_ab) - clear - 0.5, y1 = (y < on_ab ? on_ab : y) + clear - 0.5;
            double k0 = (double)(long long)y0, k1 = (double)(long long)y1;   /* to ceil, floor */
            k0 += k0 < y0;
            k1 -= k1 > y1;
            if (k1 < k0)
                continue;                 /* no k + 1/2 in [y0, y1] + 1/2 */
        }
        double t = (m - q1[major]) / (xmajor ? fx : fy);
        double minor = q1[1 - major] + t * (xmajor ? fy : fx);
        for (double cm = floor(minor - 0.5) - 0.5; cm <= minor + 1.5; cm += 1) {
            double cx = xmajor ? m : cm, cy = xmajor ? cm : m;
            if ((fabs(cx - a[0]) < margin && fabs(cy - a[1]) < margin) ||
                (fabs(cx - b[0]) < margin && fabs(cy - b[1]) < margin))
                continue;                 /* the triangle's own vertex: the same for both */
            double d1 = side(a, b, cx, cy, snap), d2 = side(q1, q2, cx, cy, snap);
            if (d1 == 0 ? !vp : d2 == 0 || (d1 > 0) != (d2 > 0)) {
                if (C && !found)
                    C[0] = cx, C[1] = cy;
                if (++found >= limit)
                    return found;
            }
        }
    }
    return found;
}

static bool sliver_holds_centre(const double a[2], const double b[2], const double q1[2],
                                const double q2[2], double snap)
{
    return sliver_count(a, b, q1, q2, snap, NULL, 1, NULL) > 0;
}

/* The window position of edge point u (the recipe's rounding, then the host's transform). */
static bool edge_window(const struct clip_window *w, const float *pa, const float *pb, double u,
                        double out[2])
{
    float p[4];
    for (int i = 0; i < 4; i++)
        p[i] = (float)((double)pa[i] + u * ((double)pb[i] - (double)pa[i]));
    return to_window(w, p, out);
}

/* The weights l (summing to 1) of the triangle's vertices whose point has window position P:
 * clip = sum l_i c_i with clip x / w and y / w those of P, two linear equations in l, so l is
 * the cross product of their rows, scaled to sum 1.  False for a triangle seen edge-on. */
static bool weights_at(const struct clip_window *w, const float *const pos[3], const double P[2],
                       double l[3])
{
    double X = (P[0] - w->viewport[0]) / (0.5 * w->viewport[2]) - 1;
    double Y = (P[1] - w->viewport[1]) / (0.5 * w->viewport[3]) - 1, r0[3], r1[3];
    for (int i = 0; i < 3; i++) {
        double c[4];
        to_clip(w, pos[i], c);
        r0[i] = c[0] - X * c[3];
        r1[i] = c[1] - Y * c[3];
    }
    l[0] = r0[1] * r1[2] - r0[2] * r1[1];
    l[1] = r0[2] * r1[0] - r0[0] * r1[2];
    l[2] = r0[0] * r1[1] - r0[1] * r1[0];
    double sum = l[0] + l[1] + l[2];
    if (!(fabs(sum) > 0) || !isfinite(sum))
        return false;
    for (int i = 0; i < 3; i++)
        l[i] /= sum;
    return true;
}

/* Does the recipe, applied in float as gen_vertex applies it, put the point on window grid
 * point Q, a quarter of a grid step or less from it before rounding (so that the host, which
 * computes the position in float, rounds it there too)? */
static bool recipe_lands_on(const struct clip_window *w, const float *const pos[3],
                            const struct clip_recipe *r, const double Q[2])
{
    float p[4];
    double c[4], g[2];
    clip_recipe_apply(r, pos, 4, p);
    to_clip(w, p, c);
    if (!(c[3] > 0) || fabs(c[0]) > c[3] || fabs(c[1]) > c[3] || fabs(c[2]) > c[3])
        return false;
    clip_to_grid(w, c, g);
    return fabs(g[0] - Q[0] * w->snap) <= 0.25 && fabs(g[1] - Q[1] * w->snap) <= 0.25;
}

/* *r made the recipe of grid point Q (weights of the triangle's vertices that land there);
 * false when none does. */
static bool grid_recipe(const struct clip_window *w, const float *const pos[3], const double Q[2],
                        struct clip_recipe *r)
{
    double l[3];
    if (!weights_at(w, pos, Q, l))
        return false;
    struct clip_recipe t = *r;
    t.kind = CLIP_V_INNER;
    memcpy(t.w, l, sizeof t.w);
    if (!recipe_lands_on(w, pos, &t, Q))
        return false;
    *r = t;
    return true;
}

/* Grid point Q for the point of recipe *r if neither sliver (prev-Q, Q-B against A-B) holds a
 * pixel centre and grid_recipe finds its recipe; then *r and prev are Q's. */
static bool try_grid_point(const struct clip_window *w, const float *const pos[3],
                           const double A[2], const double B[2], double prev[2],
                           const double Q[2], struct clip_recipe *r)
{
    if (sliver_holds_centre(A, B, prev, Q, w->snap) || sliver_holds_centre(A, B, Q, B, w->snap) ||
        !grid_recipe(w, pos, Q, r))
        return false;
    prev[0] = Q[0];
    prev[1] = Q[1];
    return true;
}

/* A pixel centre exactly on the host's line A-B, where its tie rule decides, is in every
 * sliver but those of piece edges along the line itself: the grid points exactly on A-B, one
 * every (dx, dy) / gcd(dx, dy) grid steps, nearest P0 first, strictly between prev and N along
 * the major axis (seed 13243: a centre exactly on a triangle's edge as the host clipped it at
 * x = -w, such points 0.36 px apart). */
static bool place_on_line(const struct clip_window *w, const float *const pos[3],
                          const double A[2], const double B[2], double prev[2],
                          const double P0[2], const double N[2], struct clip_recipe *r)
{
    double a[2] = { nearbyint(A[0] * w->snap), nearbyint(A[1] * w->snap) };
    double dx = nearbyint(B[0] * w->snap) - a[0], dy = nearbyint(B[1] * w->snap) - a[1];
    if (fabs(dx) > 1048576 || fabs(dy) > 1048576 || (dx == 0 && dy == 0))
        return false;
    long long p = llabs((long long)dx), q = llabs((long long)dy);
    while (q) {
        long long t = p % q;
        p = q;
        q = t;
    }
    double sx = dx / (double)p, sy = dy / (double)p, g = 1 / w->snap;
    int major = fabs(dx) >= fabs(dy) ? 0 : 1;
    double dir = (major ? dy : dx) > 0 ? 1 : -1;
    double k0 = nearbyint(((P0[0] * w->snap - a[0]) * sx + (P0[1] * w->snap - a[1]) * sy) /
                          (sx * sx + sy * sy));
    for (int j = 0; j <= 64; j++) {
        double k = k0 + (j & 1 ? 1 : -1) * ((j + 1) / 2), Q[2] = { (a[0] + k * sx) * g,
                                                                (a[1] + k * sy) * g };
        if ((Q[major] - prev[major]) * dir > 0 && (N[major] - Q[major]) * dir > 0 &&
            try_grid_point(w, pos, A, B, prev, Q, r))
            return true;
    }
    return false;
}

#define CLIP_REACH_MAX 76                 /* place_on_edge's reach at most: 12 + 64 */

/* Grid points next to the line A-B, row by row (its major axis) out from row `from` (a grid
 * row), strictly between rows lo[major] and hi[major] (in A-B's direction), the one either
 * side of the line nearer first (only one where the line runs through a grid point): up to
 * 2 (2 reach + 1) of them into Q (reach at most CLIP_REACH_MAX).  Returns how many. */
static int near_line_points(const struct clip_window *w, const double A[2], const double B[2],
                            double from, const double lo[2], const double hi[2], int reach,
                            double (*Q)[2])
{
    int major = fabs(B[0] - A[0]) >= fabs(B[1] - A[1]) ? 0 : 1, minor = 1 - major, n = 0;
    if (B[major] == A[major])
        return 0;
    double dir = B[major] > A[major] ? 1 : -1, g = 1 / w->snap;
    double slope = (B[minor] - A[minor]) / (B[major] - A[major]);
    reach = reach < CLIP_REACH_MAX ? reach : CLIP_REACH_MAX;
    for (int j = 0; j <= 2 * reach; j++) {
        double M = from + (j & 1 ? 1 : -1) * ((j + 1) / 2) * g;
        if (!((M - lo[major]) * dir > 0 && (hi[major] - M) * dir > 0))
            continue;
        double line = (A[minor] + (M - A[major]) * slope) * w->snap, fl = floor(line);
        double cand[2] = { fl, fl + 1 };
        if (line - fl > 0.5)
            cand[0] = fl + 1, cand[1] = fl;
        for (int c = 0; c < 2 - (line == fl); c++, n++) {
            Q[n][major] = M;
            Q[n][minor] = cand[c] * g;
        }
    }
    return n;
}

/* When no place along the edge keeps the slivers clear: a grid point next to the host's line
 * A-B itself.  The host rasterizes the edge between its ends rounded to the grid, up to half a
 * grid step off the line the edge's own points follow, so near an end every point of the edge
 * can round to the same side of A-B (seed 1043: a pixel centre 0.00003 px outside a glRect's
 * edge, every point rounding 0.002 px outside, the pieces covering the centre).  The point
 * is reached with weights slightly off the edge (the third vertex's a few 1/256 px over the
 * triangle's height): its attributes are those the host interpolates there.  Candidates go
 * row by row (the major axis) out from P0 (the point's place), strictly between prev and N
 * (the next point's place), nearest the line first; the choice depends on the edge's data
 * only, so a triangle sharing the edge takes the same grid point.  False: none found. */
static bool place_off_edge(const struct clip_window *w, const float *const pos[3],
                           const double A[2], const double B[2], double prev[2],
                           const double P0[2], const double N[2], int reach,
                           struct clip_recipe *r)
{
    double Q[2 * (2 * CLIP_REACH_MAX + 1)][2];
    int major = fabs(B[0] - A[0]) >= fabs(B[1] - A[1]) ? 0 : 1;
    int n = near_line_points(w, A, B, P0[major], prev, N, reach, Q);
    for (int k = 0; k < n; k++)
        if (try_grid_point(w, pos, A, B, prev, Q[k], r))
            return true;
    return place_on_line(w, pos, A, B, prev, P0, N, r);
}

static void set_edge_u(struct clip_recipe *r, double u)
{
    r->u = u;
    r->w[0] = r->w[1] = r->w[2] = 0;
    r->w[r->a] = 1 - u;
    r->w[r->b] = u;
}

/* Points pt[0..n-1] (by u) on the edge pa-pb of the triangle pos (pa = pos[pt[0]->a], pb =
 * pos[pt[0]->b]), moved along it where no sliver holds a pixel centre (bit k of *moved: point
 * k was set on the edge), or else off it next to the host's line (place_off_edge: *off).
 * Only the part of the edge inside the view volume is drawn (visible_part): a point outside
 * it is the host's to clip, and the slivers run from where the host cuts the edge
 * (regress/clip-edge-point-zclipped, seed 5070: a vertex beyond the far plane). */
static void place_on_edge(const struct clip_window *w, const float *const pos[3],
                          struct clip_recipe **pt, size_t n, unsigned *moved, bool *off)
{
    const float *pa = pos[pt[0]->a], *pb = pos[pt[0]->b];
    double A[2], B[2], lo, hi;
    if (!visible_part(w, pa, pb, &lo, &hi, A, B))
        return;
    double len = hypot(B[0] - A[0], B[1] - A[1]);
    if (len * w->snap < 2)
        return;
    double step = (hi - lo) / (len * w->snap), prev_u = lo, prev[2] = { A[0], A[1] };
    /* A step along the major axis moves the rounded point across the line by `slope` of a
     * grid step: a steep edge needs about 1/slope steps to try every offset (seed 5115: a
     * point 0.002 px off an edge of slope 1/40 left a pixel centre 0.004 px inside). */
    double dx = fabs(B[0] - A[0]), dy = fabs(B[1] - A[1]);
    double slope = fmin(dx, dy) / fmax(dx, dy);
    int reach = 12 + (int)fmin(64, ceil(1 / fmax(slope, 1.0 / 64)));
    for (size_t k = 0; k < n; k++) {
        double u0 = pt[k]->u, next_u = k + 1 < n ? fmin(pt[k + 1]->u, hi) : hi, best = u0, P[2];
        if (!(u0 > lo && u0 < hi))
            continue;                 /* clipped away: the host makes its own point */
        bool found = false;
        for (int j = 0; j <= 2 * reach; j++) {
            double u = u0 + (j & 1 ? 1 : -1) * ((j + 1) / 2) * step;
            if (!(u > prev_u && u < next_u) || !edge_window(w, pa, pb, u, P))
                continue;
            if (!sliver_holds_centre(A, B, prev, P, w->snap) &&
                !sliver_holds_centre(A, B, P, B, w->snap)) {
                best = u;
                found = true;
                break;
            }
        }
        if (!found && edge_window(w, pa, pb, u0, P)) {
            double N[2] = { B[0], B[1] };   /* the next point's place, or the edge's end */
            if (k + 1 < n && pt[k + 1]->u < hi)
                edge_window(w, pa, pb, pt[k + 1]->u, N);
            if (place_off_edge(w, pos, A, B, prev, P, N, reach, pt[k])) {
                *off = true;              /* weights of all three vertices: not the edge's */
                prev_u = u0;
                continue;                 /* prev is the point's window position */
            }
        }
        set_edge_u(pt[k], best);
        *moved |= 1u << k;
        prev_u = best;
        if (found) {                      /* P is the window position of best */
            prev[0] = P[0];
            prev[1] = P[1];
        } else if (!edge_window(w, pa, pb, best, prev)) {
            return;
        }
    }
}

/* The placement of an edge's points depends on the edge's endpoints and the points' u only
 * (and the draw's window): a triangle's neighbour across the edge, split as well, places the
 * same points on it, and takes the result kept by the first (per draw, direct-mapped; bit for
 * bit the same inputs, so the same outputs: `moved`, bit k, says which point was moved). */
struct clip_edge_memo {
    uint32_t stamp;
    unsigned char n, moved;
    float pa[4], pb[4];
    double in[CLIP_EDGE_MEMO_POINTS], out[CLIP_EDGE_MEMO_POINTS];
};

static uint32_t edge_hash(const float *pa, const float *pb, struct clip_recipe *const *pt, size_t n)
{
    uint64_t h = n;
    uint32_t w[8];
    memcpy(w, pa, 4 * sizeof *w);
    memcpy(w + 4, pb, 4 * sizeof *w);
    for (int k = 0; k < 8; k++)
        h = (h ^ w[k]) * UINT64_C(0x9e3779b97f4a7c15);
    for (size_t k = 0; k < n; k++) {
        uint64_t u;
        memcpy(&u, &pt[k]->u, sizeof u);
        h = (h ^ u) * UINT64_C(0x9e3779b97f4a7c15);
    }
    return (uint32_t)(h >> (64 - CLIP_EDGE_MEMO_BITS));
}

static void place_on_edge_memo(struct clip_build *b, const struct clip_window *w,
                               const float *const pos[3], struct clip_recipe **pt, size_t n)
{
    unsigned moved = 0;
    bool off = false;
    const float *pa = pos[pt[0]->a], *pb = pos[pt[0]->b];
    if (n > CLIP_EDGE_MEMO_POINTS || !b->edge_memo) {
        place_on_edge(w, pos, pt, n, &moved, &off);
        return;
    }
    struct clip_edge_memo *m = &b->edge_memo[edge_hash(pa, pb, pt, n)];
    bool hit = m->stamp == b->edge_stamp && m->n == n && !memcmp(m->pa, pa, sizeof m->pa) &&
               !memcmp(m->pb, pb, sizeof m->pb);
    for (size_t k = 0; k < n && hit; k++)
        hit = !memcmp(&m->in[k], &pt[k]->u, sizeof m->in[k]);
    if (hit) {
        for (size_t k = 0; k < n; k++)
            if (m->moved & (1u << k))
                set_edge_u(pt[k], m->out[k]);
        return;
    }
    m->stamp = b->edge_stamp;
    m->n = (unsigned char)n;
    memcpy(m->pa, pa, sizeof m->pa);
    memcpy(m->pb, pb, sizeof m->pb);
    for (size_t k = 0; k < n; k++)
        m->in[k] = pt[k]->u;
    place_on_edge(w, pos, pt, n, &moved, &off);
    if (off) {                            /* a point placed off the edge (place_off_edge) has */
        m->stamp = 0;                     /* weights of this triangle's third vertex: not kept */
        return;                           /* (stamps start at 1); the neighbour finds the same */
    }                                     /* grid point itself */
    m->moved = (unsigned char)moved;
    for (size_t k = 0; k < n; k++)
        m->out[k] = pt[k]->u;
}

/* ------------------------------------------------------------------------------------------ */
/* The host's near and far planes
 *
 * GL 1.3 2.11: a primitive is clipped to "-wc <= zc <= wc" (and x, y alike).  The host clips
 * every triangle it is sent on its own, so a piece that reached past the near or far plane
 * would be cut where the piece's own edges cross it, rounded to the grid off the line along
 * which the host cuts the whole triangle: a pixel centre within about 1/512 px of that line
 * would be covered by the pieces and not natively, or the reverse (seeds 7987 13243 16435
 * 26944).  So a split triangle that crosses one of these planes is cut by the splitter
 * itself (clip_split_triangle_cut): the pieces end on the plane, at the points where the
 * triangle's edges cross it (computed from the edge's data, as the host computes them, so a
 * neighbour sharing the edge gets the same point), and the points where a face boundary
 * meets the plane are moved along it to where no sliver against the host's line holds a
 * pixel centre (place_on_cut), as place_on_edge does on the triangle's own edges.  The x and
 * y planes are left to the host: they cut along the viewport's border, where no pixel centre
 * is near. */

/* The values zc + wc (near, cut 0) and wc - zc (far, cut 1) at the triangle's vertices; a
 * plane without a vertex on each side gets 1 at all three (it cuts nothing).  Returns 0 when
 * neither cuts. */
static unsigned view_cuts(const double c[3][4], double cut[CLIP_MAX_CUTS][3])
{
    unsigned n = 0;
    for (int plane = 0; plane < 2; plane++) {
        double sign = plane ? -1 : 1, v[3];
        bool in = false, out = false;
        for (int i = 0; i < 3; i++) {
            v[i] = c[i][3] + sign * c[i][2];
            in |= v[i] > 0;
            out |= v[i] < 0;
        }
        for (int i = 0; i < 3; i++)
            cut[plane][i] = in && out ? v[i] : 1;
        n += in && out;
    }
    return n ? 2 : 0;
}

/* The host's clip coordinates of object point o, in float as the vertex program computes them
 * (m[r] o0 + m[4 + r] o1 + m[8 + r] o2 + m[12 + r] o3, in that order). */
static void host_clip_float(const struct clip_window *w, const float *o, float c[4])
{
    for (int r = 0; r < 4; r++) {
        float x = (float)w->mvp[r] * o[0];
        x = x + (float)w->mvp[4 + r] * o[1];
        x = x + (float)w->mvp[8 + r] * o[2];
        c[r] = x + (float)w->mvp[12 + r] * o[3];
    }
}

/* llvmpipe's util_iround on x86-64: (int)(f + 0.5f) for f >= 0, (int)(f - 0.5f) below. */
static double host_iround(float f)
{
    return f >= 0 ? (double)(int)(f + 0.5f) : (double)(int)(f - 0.5f);
}

/* The window position (GL's, y up) of the host's float clip coordinates p, rounded to the grid
 * as the host rounds it: the viewport transform in float, p oow scale + translate (the draw
 * module's, interp in draw_pipe_clip.c and the vertex program's), in Gallium's coordinates,
 * whose y runs down from the framebuffer's top (scale -h/2, translate fb_height - y - h/2;
 * the framebuffer's top is taken to be the viewport's), then llvmpipe's setup
 * subpixel_snap(v - 0.5).  A vertex at GL y 3490.500244 / 256 is at Gallium y 4701.5 / 256
 * exactly in float (18.3652334 = 16 + 2.3652334 rounds up to the tie), which rounds away to
 * GL 3490, where GL's y rounded in double gives 3491 (seed 22152: a near-plane cut's corner
 * placed against the line it would have been on in double; the host's piece covered a pixel
 * centre the host's triangle does not). */
static void host_window_float(const struct clip_window *w, const float p[4], double out[2])
{
    float oow = 1.0f / p[3];
    float sx = (float)(0.5 * w->viewport[2]), sy = (float)(0.5 * w->viewport[3]);
    float x = p[0] * oow;
    x = x * sx;
    x = x + (float)(w->viewport[0] + 0.5 * w->viewport[2]);
    float y = p[1] * oow;
    y = y * -sy;
    y = y + sy;                                   /* fb_height - (vy + h/2), fb_height = vy + h */
    double top = w->viewport[1] + w->viewport[3];
    out[0] = (host_iround((x - 0.5f) * (float)w->snap) + 0.5 * w->snap) / w->snap;
    out[1] = top - (host_iround((y - 0.5f) * (float)w->snap) + 0.5 * w->snap) / w->snap;
}

/* The window position of a split vertex (its recipe applied in float as gen_vertex applies
 * it, then the host's transform), rounded to the grid; no view-volume test (a point on the
 * cut plane may round to either side of it).  False behind the eye. */
static bool recipe_window(const struct clip_window *w, const float *const pos[3],
                          const struct clip_recipe *r, double out[2])
{
    float p[4], c[4];
    clip_recipe_apply(r, pos, 4, p);
    host_clip_float(w, p, c);
    if (!(c[3] > 0))
        return false;
    host_window_float(w, c, out);
    return true;
}

/* Parameter of weights l along e0 -> e1 (weights too): by the largest component of e1 - e0. */
static double cut_param(const double e0[3], const double e1[3], const double l[3])
{
    int k = 0;
    for (int i = 1; i < 3; i++)
        if (fabs(e1[i] - e0[i]) > fabs(e1[k] - e0[k]))
            k = i;
    return e1[k] != e0[k] ? (l[k] - e0[k]) / (e1[k] - e0[k]) : 0;
}

static void cut_weights(const double e0[3], const double e1[3], double t, double l[3])
{
    for (int i = 0; i < 3; i++)
        l[i] = e0[i] + t * (e1[i] - e0[i]);
}

/* The ends of the edge the host's clipped polygon of the triangle has on view plane `plane`
 * (4 near, 5 far), rounded to the grid.  The host (Mesa's draw module) clips plane by plane,
 * -x, +x, -y, +y first: where the triangle also crosses one of those, the edge along the
 * near or far plane ends on the viewport's border, not at the triangle's own edge (seed
 * 7889: a strip triangle cut at x = w before z = -w, the line 0.0005 px from a pixel
 * centre through a point beyond the border).  Followed here as the draw module computes it,
 * in float (do_clip_tri and interp in draw_pipe_clip.c): the vertices' clip coordinates
 * from the vertex program (host_clip_float), each plane's distance w -+ x, the new point
 * from the vertex outside, out + t (in - out) at t = d_out / (d_out - d_in), then the
 * viewport in float (seed 22152: the near-plane line computed in double passed 0.001 px from
 * a pixel centre on the other side of it than the host's), each point knowing the planes it
 * lies on.  False when the polygon has no such edge. */
static bool host_cut_edge(const struct clip_window *w, const float *const pos[3], int plane,
                          double A[2], double B[2])
{
    float c[2][16][4];
    unsigned on[2][16], n = 3, cur = 0;
    for (int i = 0; i < 3; i++) {
        host_clip_float(w, pos[i], c[0][i]);
        on[0][i] = 0;
    }
    for (int p = 0; p < 6 && n >= 3; p++) {
        int axis = p / 2;
        /* Mesa's order: x <= w, x >= -w, y <= w, y >= -w, z >= -w (near), z <= w (far) */
        float sign = (p & 1) == (p < 4) ? 1.0f : -1.0f;
        unsigned m = 0, nxt = cur ^ 1;
        for (unsigned k = 0; k < n && m + 2 <= 16; k++) {
            const float *a = c[cur][k], *b = c[cur][(k + 1) % n];
            float da = a[3] + sign * a[axis], db = b[3] + sign * b[axis];
            if (!(da < 0)) {
                memcpy(c[nxt][m], a, sizeof c[0][0]);
                on[nxt][m++] = on[cur][k];
            }
            if ((da < 0) != (db < 0)) {
                const float *out = da < 0 ? a : b, *in = da < 0 ? b : a;
                float dout = da < 0 ? da : db, din = da < 0 ? db : da;
                float t = dout / (dout - din);
                for (int r = 0; r < 4; r++)
                    c[nxt][m][r] = out[r] + t * (in[r] - out[r]);
                on[nxt][m++] = (on[cur][k] & on[cur][(k + 1) % n]) | 1u << p;
            }
        }
        n = m;
        cur = nxt;
    }
    for (unsigned k = 0; k < n && n >= 3; k++) {
        unsigned j = (k + 1) % n;
        if ((on[cur][k] & on[cur][j]) >> plane & 1 && c[cur][k][3] > 0 && c[cur][j][3] > 0) {
            host_window_float(w, c[cur][k], A);
            host_window_float(w, c[cur][j], B);
            return true;
        }
    }
    return false;
}

/* Keeps (in order) the points pt[0 .. n-1] (parameters t) whose window positions lie strictly
 * between the ends A and B of the host's clipped edge; returns how many.  Where the host clips
 * the triangle at x = +-w or y = +-w before the near or far plane, its edge along that plane
 * ends on the viewport's border (host_cut_edge), and a point of the pieces beyond it lies
 * outside the viewport, where the host cuts the pieces along the border too: no pixel centre
 * is near it, so it needs no place.  Placed between A and B instead, it would no longer be on
 * the face boundary it stands for (seed 3768: the point where a +X/+Y boundary met the far
 * plane, 3 px above the viewport's top, went to a grid point inside by place_off_edge, and
 * the +Y piece covered a wedge of the +X face's pixels). */
static size_t within_host_edge(const struct clip_window *w, const float *const pos[3],
                               const double A[2], const double B[2], struct clip_recipe **pt,
                               double *t, size_t n)
{
    double ex = B[0] - A[0], ey = B[1] - A[1], len2 = ex * ex + ey * ey;
    size_t m = 0;
    for (size_t k = 0; k < n; k++) {
        double P[2];
        if (!recipe_window(w, pos, pt[k], P))
            continue;
        double s = ((P[0] - A[0]) * ex + (P[1] - A[1]) * ey) / len2;
        if (s > 0 && s < 1) {
            pt[m] = pt[k];
            t[m++] = t[k];
        }
    }
    return m;
}

/* The corners of the pieces that lie on cut plane `cut` (recipe field) inside the triangle,
 * between its two points on the triangle's edges (the host's line there): each moved along
 * the plane (weights between those two points'), a grid step at a time, to the nearest place
 * whose slivers hold no pixel centre.  The pieces sharing such a corner share the vertex. */
static void place_on_cut(const struct clip_window *w, const float *const pos[3],
                         struct clip_split *s, const unsigned char *used, unsigned cut)
{
    struct clip_recipe *end[2], *pt[CLIP_MAX_PLANES];
    size_t nend = 0, n = 0;
    for (size_t i = 0; i < s->nv; i++) {
        struct clip_recipe *r = &s->v[i];
        if (r->cut != cut || !used[i])
            continue;
        if (r->kind == CLIP_V_EDGE && nend < 2)
            end[nend++] = r;
        else if (r->kind == CLIP_V_INNER && n < CLIP_MAX_PLANES)
            pt[n++] = r;
    }
    double A[2], B[2], E[2];
    if (nend != 2 || !n || !recipe_window(w, pos, end[0], A) || !recipe_window(w, pos, end[1], B))
        return;
    /* The host's line: its ends as the host clips, in end[0] -> end[1]'s direction. */
    double H[2][2];
    bool host_ends = host_cut_edge(w, pos, 3 + (int)cut, H[0], H[1]);
    if (host_ends) {
        int first = (H[1][0] - H[0][0]) * (B[0] - A[0]) + (H[1][1] - H[0][1]) * (B[1] - A[1]) < 0;
        memcpy(E, H[first], sizeof E);
        memcpy(B, H[!first], sizeof B);
        memcpy(A, E, sizeof A);
    }
    double len = hypot(B[0] - A[0], B[1] - A[1]), t[CLIP_MAX_PLANES];
    if (len * w->snap < 2)
        return;
    const double *e0 = end[0]->w, *e1 = end[1]->w;
    for (size_t k = 0; k < n; k++)
        t[k] = cut_param(e0, e1, pt[k]->w);
    for (size_t i = 1; i < n; i++)                /* by t (few points: insertion) */
        for (size_t j = i; j > 0 && t[j - 1] > t[j]; j--) {
            double x = t[j];
            struct clip_recipe *r = pt[j];
            t[j] = t[j - 1], pt[j] = pt[j - 1];
            t[j - 1] = x, pt[j - 1] = r;
        }
    if (host_ends)
        n = within_host_edge(w, pos, A, B, pt, t, n);
    double step = 1 / (len * w->snap), prev_t = 0, prev[2] = { A[0], A[1] };
    double dx = fabs(B[0] - A[0]), dy = fabs(B[1] - A[1]);
    double slope = fmin(dx, dy) / fmax(dx, dy);
    int reach = 12 + (int)fmin(64, ceil(1 / fmax(slope, 1.0 / 64)));
    for (size_t k = 0; k < n; k++) {
        double next_t = k + 1 < n ? t[k + 1] : 1, P[2], P0[2], N[2];
        struct clip_recipe r = *pt[k];
        bool found = false;
        for (int j = 0; j <= 2 * reach && !found; j++) {
            double v = t[k] + (j & 1 ? 1 : -1) * ((j + 1) / 2) * step;
            if (!(v > prev_t && v < next_t))
                continue;
            cut_weights(e0, e1, v, r.w);
            if (recipe_window(w, pos, &r, P) && !sliver_holds_centre(A, B, prev, P, w->snap) &&
                !sliver_holds_centre(A, B, P, B, w->snap)) {
                memcpy(pt[k]->w, r.w, sizeof r.w);
                t[k] = v;
                found = true;
            }
        }
        /* None: a grid point next to (or on) the host's line, as on a triangle's edge. */
        if (!found && recipe_window(w, pos, pt[k], P0) &&
            (k + 1 < n ? recipe_window(w, pos, pt[k + 1], N) : (N[0] = B[0], N[1] = B[1], true)) &&
            place_off_edge(w, pos, A, B, prev, P0, N, reach, pt[k])) {
            prev_t = t[k];
            continue;                     /* prev is the point's window position */
        }
        prev_t = t[k];
        if (!recipe_window(w, pos, pt[k], prev))
            return;
    }
}

/* Every point of the pieces on the triangle's own edges, edge by edge in canonical order.
 * Only the points drawn (corners of some piece: the merge drops the edge points where the
 * face tuple does not change, clip_split.h): the slivers are those between the line and the
 * pieces' own edges, and a dropped point between two drawn ones would make place_on_edge
 * judge two half-slivers that no piece has instead of the one sliver the host rasterizes
 * (regress/clip-dropped-edge-point-coverage).  Returns false when out of memory. */
static bool place_edge_points(struct clip_build *b, const struct clip_draw *d, const size_t tri[3],
                              struct clip_split *s, unsigned ncut)
{
    if (!grow((void **)&b->used, &b->cap_used, s->nv, 1))
        return false;
    memset(b->used, 0, s->nv);
    for (size_t p = 0; p < s->npiece; p++)
        for (unsigned k = 0; k < s->piece[p].count; k++)
            b->used[s->poly[s->piece[p].first + k]] = 1;
    struct clip_recipe *pt[3][3][CLIP_MAX_PLANES];
    size_t n[3][3] = { { 0 } };
    const float *const pos[3] = { d->v[tri[0]].pos, d->v[tri[1]].pos, d->v[tri[2]].pos };
    for (size_t i = 0; i < s->nv; i++) {
        const struct clip_recipe *r = &s->v[i];
        if (r->kind == CLIP_V_EDGE && !r->cut && b->used[i] && r->a < 3 && r->b < 3 &&
            r->a != r->b && n[r->a][r->b] < CLIP_MAX_PLANES)
            pt[r->a][r->b][n[r->a][r->b]++] = &s->v[i];
    }
    for (unsigned a = 0; a < 3; a++)
        for (unsigned e = 0; e < 3; e++) {
            size_t m = n[a][e];
            struct clip_recipe **q = pt[a][e];
            for (size_t i = 1; i < m; i++)        /* by u (few points: insertion) */
                for (size_t j = i; j > 0 && q[j - 1]->u > q[j]->u; j--) {
                    struct clip_recipe *t = q[j];
                    q[j] = q[j - 1];
                    q[j - 1] = t;
                }
            if (m)
                place_on_edge_memo(b, d->window, pos, q, m);
        }
    for (unsigned k = 0; k < CLIP_MAX_CUTS && ncut; k++)   /* (no cut: no point on one) */
        place_on_cut(d->window, pos, s, b->used, k + 1);
    return true;
}

/* ------------------------------------------------------------------------------------------ */
/* The face boundaries inside a triangle
 *
 * Two pieces of a split triangle meet along a face boundary.  In window space it is a straight
 * line (the boundary is linear in the triangle's homogeneous weights, and the projective map
 * takes lines to lines), and natively the host changes face there fragment by fragment, by the
 * direction it interpolates at each pixel centre.  The pieces' common edge runs between its
 * ends rounded to the host's grid, and moved along the triangle's edges by place_on_edge (up
 * to a tenth of a pixel where the edge is steep), so it passes off the line: a pixel centre
 * between the two takes the other piece, and so the other face (seeds 15052 and 16864 of
 * generator 2, 96618 of generator 1: centres 0.001-0.005 px from a boundary; three centres
 * 0.02 px from one on test_clip_render's lit_flat sphere).  Where there are such centres the
 * common edge a-b gets one more corner M, a grid point near the line, where a-M and M-b
 * together have fewer of them (within the viewport's columns); the new edges are looked at
 * again, against the same line, until none is left or no corner helps.  Both pieces take M;
 * each is drawn as a fan from a corner from which every fan triangle keeps the triangle's
 * winding (M, for the piece it bends into), so together they cover what they covered.  M is
 * interior: no other triangle has it. */

#define CLIP_BEND_CORNERS 32              /* pieces with more corners are left as they are */
#define CLIP_BEND_MAX 16                  /* corners added to one triangle at most */
#define CLIP_BEND_COUNT 64                /* centres counted per edge at most */

/* The window position of a recipe's point, unrounded (in double from the triangle's
 * vertices: on the exact face boundary where the splitter put it).  False behind the eye. */
static bool exact_window(const struct clip_window *w, const float *const pos[3],
                         const struct clip_recipe *r, double out[2])
{
    double p[4], c[4];
    clip_recipe_apply_d(r, pos, 4, p);
    for (int i = 0; i < 4; i++)
        c[i] = w->mvp[i] * p[0] + w->mvp[4 + i] * p[1] + w->mvp[8 + i] * p[2] +
               w->mvp[12 + i] * p[3];
    return clip_to_point(w, c, out);
}

/* Do the fan triangles of polygon V[0..n-1] from corner `apex` all keep winding `sign` (or
 * have no area)?  Exact (side(): grid points). */
static bool fan_keeps_winding(const double (*V)[2], unsigned n, unsigned apex, double sign,
                              double snap)
{
    for (unsigned k = 1; k + 1 < n; k++) {
        const double *p = V[apex], *q = V[(apex + k) % n], *r = V[(apex + k + 1) % n];
        if (side(p, q, r[0], r[1], snap) * sign < 0)
            return false;
    }
    return true;
}

/* A corner for a polygon with M put after corner `after`: M itself when the fan from M keeps
 * the winding, else the first corner that does; -1 when none does.  V[] has room for the
 * polygon's count + 1 window positions; the polygon's own are in V[0..n-1], and are again on
 * return. */
static int bent_apex(double (*V)[2], unsigned n, unsigned after, const double M[2],
                     double sign, double snap)
{
    for (unsigned k = n; k > after + 1; k--)
        memcpy(V[k], V[k - 1], sizeof V[0]);
    memcpy(V[after + 1], M, sizeof V[0]);
    int apex = -1;
    if (fan_keeps_winding((const double (*)[2])V, n + 1, after + 1, sign, snap))
        apex = (int)after + 1;
    for (unsigned k = 0; k <= n && apex < 0; k++)
        if (fan_keeps_winding((const double (*)[2])V, n + 1, k, sign, snap))
            apex = (int)k;
    for (unsigned k = after + 1; k < n; k++)
        memcpy(V[k], V[k + 1], sizeof V[0]);
    return apex;
}

/* The window positions (rounded) of piece p's corners into V, its winding's sign into *sign;
 * false when it has too many corners, one behind the eye or too far out for side(), or no
 * area. */
static bool piece_window(const struct clip_window *w, const float *const pos[3],
                         const struct clip_split *s, size_t p, double (*V)[2], double *sign)
{
    const struct clip_piece *pc = &s->piece[p];
    if (pc->count + 1 > CLIP_BEND_CORNERS)
        return false;
    for (unsigned k = 0; k < pc->count; k++)
        if (!recipe_window(w, pos, &s->v[s->poly[pc->first + k]], V[k]) ||
            !(fabs(V[k][0]) < 65536 && fabs(V[k][1]) < 65536))
            return false;
    double area = 0;
    for (unsigned k = 1; k + 1 < pc->count; k++)
        area += side(V[0], V[k], V[k + 1][0], V[k + 1][1], w->snap);
    *sign = area > 0 ? 1 : area < 0 ? -1 : 0;
    return *sign != 0;
}

/* Piece p's edge from corner k to k + 1 and piece q's from corner kq to kq + 1, the same
 * boundary the other way round, on the line T0-T1 and with `wrong` centres on the wrong side
 * (C the first found): a corner M for it that leaves fewer (the recipe into the split, both
 * polygons rewritten, M's id into *id).  Returns 1 when bent, 0 when left, -1 when out of
 * memory. */
static int bend_boundary(const struct clip_window *w, const float *const pos[3],
                         struct clip_split *s, const double T0[2], const double T1[2],
                         const double C[2], int wrong, size_t p, unsigned k, size_t q,
                         unsigned kq, const double vp[4], unsigned *id)
{
    double Vp[CLIP_BEND_CORNERS][2], Vq[CLIP_BEND_CORNERS][2], sp, sq;
    unsigned np = s->piece[p].count, nq = s->piece[q].count;
    if (!piece_window(w, pos, s, p, Vp, &sp) || !piece_window(w, pos, s, q, Vq, &sq))
        return 0;
    const double *Q0 = Vp[k], *Q1 = Vp[(k + 1) % np];
    /* Candidates row by row (the major axis) out from the centre found, the grid points
     * either side of the line, nearer first; within 1/16 px of it (each costs two counts
     * along the edge; on the benchmark's turned sphere every corner taken was within two grid
     * steps, and an edge no corner helps tried them all). */
    double cands[2 * (2 * 16 + 1)][2];
    int major = fabs(T1[0] - T0[0]) >= fabs(T1[1] - T0[1]) ? 0 : 1;
    int ncand = near_line_points(w, T0, T1, C[major], Q0, Q1, 16, cands);
    for (int j = 0; j < ncand; j++) {
        const double *M = cands[j];
        int left = sliver_count(T0, T1, Q0, M, w->snap, vp, wrong, NULL);
        if (left < wrong)
            left += sliver_count(T0, T1, M, Q1, w->snap, vp, wrong - left, NULL);
        struct clip_recipe r = { .kind = CLIP_V_INNER };
        if (left >= wrong || !grid_recipe(w, pos, M, &r))
            continue;
        int ap = bent_apex(Vp, np, k, M, sp, w->snap);
        int aq = ap < 0 ? -1 : bent_apex(Vq, nq, kq, M, sq, w->snap);
        if (aq < 0)
            continue;
        int v = clip_split_add_vertex(s, &r);
        if (v < 0 || !clip_split_insert_corner(s, p, k, (unsigned)v, (unsigned)ap) ||
            !clip_split_insert_corner(s, q, kq, (unsigned)v, (unsigned)aq))
            return -1;
        *id = (unsigned)v;
        return 1;
    }
    return 0;
}

/* The line an edge of vertices ia, ib lies on: from b->exact for the split's own vertices
 * (the recipes before place_edge_points), else that of the corner bend_boundaries added. */
static bool boundary_line(const struct clip_build *b, const struct clip_window *w,
                          const float *const pos[3], unsigned ia, unsigned ib, double T0[2],
                          double T1[2])
{
    if (ia >= b->nexact || ib >= b->nexact) {
        const double *l = b->bend_line[(ia >= b->nexact ? ia : ib) - b->nexact];
        memcpy(T0, l, 2 * sizeof *T0);
        memcpy(T1, l + 2, 2 * sizeof *T1);
        return true;
    }
    return exact_window(w, pos, &b->exact[ia], T0) && exact_window(w, pos, &b->exact[ib], T1);
}

/* Every boundary between two pieces of other faces, once each (from the piece that has it
 * from the lower vertex id to the higher).  False when out of memory. */
static bool bend_boundaries(struct clip_build *b, const struct clip_draw *d,
                            const float *const pos[3])
{
    struct clip_split *s = &b->split;
    const struct clip_window *w = d->window;
    const double vp[4] = { w->viewport[0], w->viewport[1], w->viewport[0] + w->viewport[2],
                           w->viewport[1] + w->viewport[3] };
    unsigned bends = 0;
    for (size_t p = 0; p < s->npiece; p++) {
        for (unsigned k = 0; k < s->piece[p].count; k++) {
            const struct clip_piece *pc = &s->piece[p];
            unsigned ia = s->poly[pc->first + k], ib = s->poly[pc->first + (k + 1) % pc->count];
            if (s->edge[pc->first + k] >= 0 || ia >= ib)
                continue;
            double T0[2], T1[2], Q0[2], Q1[2], C[2];
            int wrong;
            if (!recipe_window(w, pos, &s->v[ia], Q0) || !recipe_window(w, pos, &s->v[ib], Q1) ||
                !boundary_line(b, w, pos, ia, ib, T0, T1) ||
                !(wrong = sliver_count(T0, T1, Q0, Q1, w->snap, vp, CLIP_BEND_COUNT, C)))
                continue;
            size_t q = SIZE_MAX;
            unsigned kq = 0, id = 0;
            for (size_t o = 0; o < s->npiece && q == SIZE_MAX; o++) {
                const struct clip_piece *po = &s->piece[o];
                if (o == p || !memcmp(po->face, pc->face, b->nunits))
                    continue;
                for (unsigned j = 0; j < po->count; j++)
                    if (s->poly[po->first + j] == ib &&
                        s->poly[po->first + (j + 1) % po->count] == ia) {
                        q = o, kq = j;
                        break;
                    }
            }
            if (q == SIZE_MAX || bends >= CLIP_BEND_MAX)
                continue;
            if (!grow((void **)&b->bend_line, &b->cap_bend_line, bends + 1, sizeof *b->bend_line))
                return false;
            int bent = bend_boundary(w, pos, s, T0, T1, C, wrong, p, k, q, kq, vp, &id);
            if (bent < 0)
                return false;
            if (bent) {                   /* the new corner's edges lie on the same line */
                double *l = b->bend_line[id - b->nexact];
                l[0] = T0[0], l[1] = T0[1], l[2] = T1[0], l[3] = T1[1];
                bends++;
                k = (unsigned)-1;         /* piece p rewritten: its edges again from the first */
            }
        }
    }
    return true;
}

/* corner_window's result from the corner's clip coordinates c (to_window's steps after its
 * to_clip: a triangle's own vertex, whose clip coordinates emit_triangle has). */
static void clip_corner(const struct clip_window *w, const double c[4], struct clip_corner_win *cw)
{
    if (!(c[3] > 0) || fabs(c[0]) > c[3] || fabs(c[1]) > c[3] || fabs(c[2]) > c[3]) {
        cw->state = 2;
        return;
    }
    clip_to_window(w, c, cw->p);
    cw->state = 1;
}

static bool corner_window(const struct clip_window *w, const struct cs_emu_vertex *v,
                          struct clip_corner_win *cw)
{
    if (!cw->state)
        cw->state = to_window(w, v->pos, cw->p) ? 1 : 2;
    return cw->state == 1;
}

/* A fan triangle of a piece with two equal positions (several corners of a piece at the point
 * where a direction vanishes, which every face meets): in polygon mode FILL it makes no
 * fragment, so it is not sent.  Besides saving work this avoids an llvmpipe bug (Mesa 22.3.6):
 * in a GL_TRIANGLES draw of 9 vertices, one triangle followed (or preceded) by two whose
 * positions coincide is not drawn at all (softpipe draws it; 6 or 12 vertices draw it;
 * regress/clip-degenerate-pieces-coverage).  In LINE and POINT modes they are kept. */
static bool zero_area(const struct clip_build *b, const struct clip_window *w,
                      const struct cs_emu_vertex *gv, struct clip_corner_win *const *cw, unsigned i,
                      unsigned j, unsigned k)
{
    if (b->edge_flags || b->point_mode)
        return false;
    const struct cs_emu_vertex *p = &gv[i], *q = &gv[j], *r = &gv[k];
    if (!memcmp(p->pos, q->pos, sizeof p->pos) || !memcmp(q->pos, r->pos, sizeof p->pos) ||
        !memcmp(p->pos, r->pos, sizeof p->pos))
        return true;
    /* Corners computed by different recipes can differ in object space and still land on the
     * same point of the host's grid: zero area there as well, the same nothing drawn, and the
     * same llvmpipe bug when sent (regress/clip-degenerate-window-pieces, seed 9394: a
     * reflection-mapped glRect lost a piece beside such ones).  A triangle the host clips is
     * kept. */
    if (!w || !corner_window(w, p, cw[i]) || !corner_window(w, q, cw[j]) ||
        !corner_window(w, r, cw[k]))
        return false;
    return side(cw[i]->p, cw[j]->p, cw[k]->p[0], cw[k]->p[1], w->snap) == 0;
}

/* The corners of piece pc (of run r) into gv[0 .. count-1] (back colours into gb), each split
 * vertex generated once per triangle (gen_attrs), each corner taking its piece's face
 * coordinates (gen_faces); their window positions' places into b->gen_win. */
static inline __attribute__((always_inline)) void
piece_corners(struct clip_build *b, const struct clip_draw *d, const size_t tri[3], size_t prov,
              const bool *centre, const struct clip_piece *pc, const struct clip_run *r,
              struct cs_emu_vertex *gv, struct cs_emu_vertex *gb, const double (*clip)[4])
{
    const struct clip_split *s = &b->split;
    for (unsigned k = 0; k < pc->count; k++) {
        struct clip_split_vertex *sv = &b->sv[s->poly[pc->first + k]];
        if (sv->stamp != b->sv_stamp) {
            const struct clip_recipe *rc = &s->v[s->poly[pc->first + k]];
            gen_attrs(b, d, tri, rc, prov, &sv->v, gb ? &sv->back : NULL, sv->dir);
            sv->win.state = 0;
            if (clip && rc->kind == CLIP_V_ORIG)  /* the triangle's vertex: its position's */
                clip_corner(d->window, clip[rc->a], &sv->win);
            sv->stamp = b->sv_stamp;
        }
        copy_sent(b, d, &gv[k], &sv->v, false);
        if (gb)
            copy_sent(b, d, &gb[k], &sv->back, false);
        gen_faces(b, r, sv->dir, centre, &gv[k], gb ? &gb[k] : NULL);
        b->gen_win[k] = &sv->win;
    }
}

/* The pieces of the split triangle (clip_split_triangle gave np), each as a fan of triangles
 * into the run of its faces. */
static bool emit_pieces(struct clip_build *b, const struct clip_draw *d, const size_t tri[3],
                        const unsigned char boundary[3], size_t prov, const bool *centre,
                        size_t np, const double (*clip)[4])
{
    const struct clip_split *s = &b->split;
    bool back = d->lit_back != NULL;
    /* Each split vertex is generated once (gen_attrs), each piece's corners take its face
     * coordinates (gen_faces). */
    size_t had = b->cap_sv;
    if (!grow((void **)&b->sv, &b->cap_sv, s->nv, sizeof *b->sv))
        return false;
    for (size_t i = had; i < b->cap_sv; i++)
        b->sv[i].stamp = 0;               /* stamps start at 1 */
    if (++b->sv_stamp == 0) {
        for (size_t i = 0; i < b->cap_sv; i++)
            b->sv[i].stamp = 0;
        b->sv_stamp = 1;
    }
    for (size_t p = 0; p < np; p++) {
        const struct clip_piece *pc = &s->piece[p];
        struct clip_run *r = get_run(b, CLIP_CPU, GL_TRIANGLES, pc->face);
        if (!r || !grow((void **)&b->gen, &b->cap_gen, 2 * (size_t)pc->count, sizeof *b->gen) ||
            !grow((void **)&b->gen_win, &b->cap_gen_win, pc->count, sizeof *b->gen_win))
            return false;
        /* Each polygon vertex once (the fan repeats them), then the fan from the piece's
         * first vertex: edge k of the polygon is (k, k+1). */
        struct cs_emu_vertex *gv = b->gen, *gb = b->gen + pc->count;
        piece_corners(b, d, tri, prov, centre, pc, r, gv, back ? gb : NULL, clip);
        if (!run_reserve(r, 3 * (size_t)(pc->count - 2), back))
            return false;
        for (unsigned k = 1; k + 1 < pc->count; k++) {
            if (zero_area(b, d->window, gv, b->gen_win, 0, k, k + 1))
                continue;
            unsigned corner[3] = { 0, k, k + 1 };
            for (int j = 0; j < 3; j++) {
                unsigned at = corner[j], next = corner[(j + 1) % 3];
                bool polygon_edge = next == (at + 1) % pc->count;
                int e = polygon_edge ? s->edge[pc->first + at] : -1;
                const struct clip_recipe *rc = &s->v[s->poly[pc->first + at]];
                /* GL 1.3, 3.5.4: in POINT mode "polygon vertices that are marked as the start of
                 * a boundary edge are drawn as points": only the primitive's own vertices. */
                if (b->point_mode && rc->kind != CLIP_V_ORIG)
                    e = -1;
                float flag = e >= 0 ? boundary[e] : 0;
                put_copy(b, d, r, &gv[at], back ? &gb[at] : NULL, flag);
            }
        }
    }
    return true;
}

/* A triangle to split that the host sees edge-on: its three window positions, rounded to the
 * grid, on one line (positions that differ in depth only: seed 40396, a sphere's triangle
 * with two vertices on one window point).  In polygon mode FILL the host draws no fragment
 * of it, while its pieces, whose corners round on their own, make slivers that can cover a
 * pixel centre; so nothing is drawn.  A vertex outside the view volume as well (seed 84682,
 * one beyond y = w): the host's clip points lie on the same line.  Every vertex in front of
 * the eye (w > 0: a window position), and not in LINE or POINT mode. */
static bool window_edge_on(const struct clip_build *b, const struct clip_window *w,
                           const double c[3][4])
{
    double p[3][2];
    if (b->edge_flags || b->point_mode)
        return false;
    for (int i = 0; i < 3; i++) {
        if (!(c[i][3] > 0))
            return false;
        clip_to_window(w, c[i], p[i]);
        if (!(fabs(p[i][0]) < 65536 && fabs(p[i][1]) < 65536))
            return false;                 /* side() exact only for such coordinates */
    }
    return side(p[0], p[1], p[2][0], p[2][1], w->snap) == 0;
}

/* A triangle with two equal positions, in polygon mode FILL: it has no area, makes no fragment
 * (GL 1.3 3.5.1), and is not sent (walk_independent, emit_triangle), as zero_area leaves out
 * such fan triangles of the pieces and `degenerate` such strip triangles: sent whole into the
 * run of a face that pieces of another triangle also have, it triggers the llvmpipe bug
 * described at zero_area (seed 9110 of generator 2: a DrawElements GL_TRIANGLES whose second
 * triangle is one vertex three times, on the face of a piece of the first; that run of 9
 * vertices drew nothing of the piece; the host, given the draw as it is, draws it). */
static bool coincident_corners(const struct clip_build *b, const struct clip_draw *d,
                               const size_t tri[3])
{
    if (b->edge_flags || b->point_mode)
        return false;
    const float *p = d->v[tri[0]].pos, *q = d->v[tri[1]].pos, *r = d->v[tri[2]].pos;
    size_t n = sizeof d->v[0].pos;
    return !memcmp(p, q, n) || !memcmp(q, r, n) || !memcmp(p, r, n);
}

/* One triangle of a decomposed primitive: tri[0..2] in the host's order, boundary[k] the edge
 * flag of edge tri[k] -> tri[k+1] (0 for an internal diagonal), prov the vertex whose colours
 * flat shading gives it (tri[2], except in llvmpipe's quads split along 0-2). */
static bool emit_triangle(struct clip_build *b, const struct clip_draw *d, const size_t tri[3],
                          const unsigned char boundary[3], size_t prov)
{
    if (coincident_corners(b, d, tri))
        return true;
    bool centre[CLIP_MAX_UNITS];
    for (unsigned k = 0; k < b->nunits; k++)
        centre[k] = all_zero(b, d, tri, 3, k);
    set_tie_ok(b, d, tri, 0, 3);
    signed char face[CLIP_MAX_UNITS];
    bool whole = uniform_tri(b, d, tri, face);
    if (whole && !(b->flat && prov != tri[2])) {
        for (unsigned k = 0; k < b->nunits; k++)
            if (face[k] < 0)
                face[k] = (signed char)cs_cube_select_f(vdir(b, d, tri[0]) + 3 * k, NULL, NULL);
        struct clip_run *r = get_run(b, CLIP_HOST, GL_TRIANGLES, face);
        if (!r)
            return false;
        for (int k = 0; k < 3; k++)
            if (!push_orig(b, d, r, tri[k], centre, b->edge_flags ? boundary[k] : -1))
                return false;
        return true;
    }
    if (whole) {
        /* Flat shading from a vertex outside the triangle: the host cannot be told, so the
         * triangle is ours, its colours the provoking vertex's. */
        for (unsigned k = 0; k < b->nunits; k++)
            if (face[k] < 0)
                face[k] = (signed char)cs_cube_select_f(vdir(b, d, tri[0]) + 3 * k, NULL, NULL);
        struct clip_run *r = get_run(b, CLIP_CPU, GL_TRIANGLES, face);
        if (!r)
            return false;
        for (int k = 0; k < 3; k++) {
            struct clip_recipe rc = { .kind = CLIP_V_ORIG, .a = (unsigned char)k };
            rc.w[k] = 1;
            if (!push_gen(b, d, r, tri, &rc, centre, boundary[k], prov))
                return false;
        }
        return true;
    }
    const float *dirs[3] = { vdir(b, d, tri[0]), vdir(b, d, tri[1]), vdir(b, d, tri[2]) };
    const float *const pos[3] = { d->v[tri[0]].pos, d->v[tri[1]].pos, d->v[tri[2]].pos };
    double cut[CLIP_MAX_CUTS][3];
    unsigned ncut = 0;
    double c[3][4];                       /* the vertices' clip coordinates, once for all */
    if (d->window) {
        for (int i = 0; i < 3; i++)
            to_clip(d->window, pos[i], c[i]);
        if (window_edge_on(b, d->window, c))
            return true;
        ncut = view_cuts(c, cut);
    }
    if (!clip_split_triangle_cut(&b->split, b->nunits, dirs, ncut, cut))
        return false;
    if (d->window) {
        /* The vertices as split (bend_boundaries, for pieces filled, needs their exact
         * places), then placed. */
        struct clip_split *s = &b->split;
        bool bend = s->npiece > 1 && !b->edge_flags && !b->point_mode;
        if (bend) {
            if (!grow((void **)&b->exact, &b->cap_exact, s->nv, sizeof *b->exact))
                return false;
            memcpy(b->exact, s->v, s->nv * sizeof *s->v);
            b->nexact = s->nv;
        }
        if (!place_edge_points(b, d, tri, s, ncut) || (bend && !bend_boundaries(b, d, pos)))
            return false;
    }
    size_t np = b->split.npiece;
    return emit_pieces(b, d, tri, boundary, prov, centre, np, d->window ? c : NULL);
}

/* ------------------------------------------------------------------------------------------ */
/* Points splitting a line segment
 *
 * The host rasterizes an x-major segment (y-major alike) one pixel per column: GL 1.3 3.4.1's
 * diamond exit, which llvmpipe draws as a parallelogram one pixel high, so column x's pixel is
 * the row k with k <= y(x's centre) < k + 1, and a segment draws the pixel whose diamond it
 * leaves.  A segment cut into pieces at the face boundaries must pick the same pixels, each
 * from the piece whose face holds its centre:
 *  - the piece that leaves a pixel's diamond draws it, so the split point must lie past the
 *    exit of the last column before the boundary and before the exit of the first one after
 *    it (regress/clip-line-split-diamond, seed 5960: a point between a centre and its exit
 *    gave that pixel to the next piece and its face);
 *  - the pieces run from the split point rounded to the host's 1/256 grid, a little off the
 *    line: no column may see its row boundary between the line and the piece, and no piece
 *    of a nearly diagonal segment may have the other major axis (regress/clip-line-split-row,
 *    seed 5769).
 * So the point moves, a grid step at a time, to the nearest place inside that interval where
 * neither holds.  Segments shorter than a pixel too: the host interpolates a line's attributes
 * along its major axis only (lp_setup_line.c's wide-line formula, dady = 0 for x-major), so an
 * end pixel samples the direction at its column centre, which may lie past the segment's end,
 * beyond the end piece's face boundary: the end piece must be the one that leaves its diamond
 * (seeds 55900, 96881: a 0.9 px segment split inside the diamond it starts in, left unplaced,
 * gave the pixel to the other piece and face; regress/clip-line-short-split-*).  A segment
 * the host clips is cut at its clip points and placed between them (visible_part,
 * regress/clip-line-clipped-ends).  The lines compared are those the host's line setup draws
 * between its moved and rounded ends (line_ends, host_snap), the host's whole segment's and
 * each piece's (seed 6177, a row boundary 0.0009 px from a 45.01-degree line, open while the
 * pieces were judged between their rounded ends, agrees with it); the whole segment's ends
 * as the host's draw module computes them in float (host_line_end; seed 29240, a cut end on
 * a rounding tie, regress/clip-line-clipped-end-tie). */

/* u of the point of the segment (clip coordinates ca -> cb) whose window coordinate `major`
 * is `value` (the projective map inverted), or -1. */
static double u_at(const struct clip_window *w, const double ca[4], const double cb[4], int major,
                   double value)
{
    double ndc = (value - w->viewport[major]) / (0.5 * w->viewport[2 + major]) - 1;
    double den = (cb[major] - ca[major]) - ndc * (cb[3] - ca[3]);
    return den != 0 ? (ndc * ca[3] - ca[major]) / den : -1;
}

/* The side of decision point (cx, cy) of the line a-b (major axis `major`) as the host
 * resolves a point exactly on it: its parallelogram's edges half a pixel either side follow
 * the top-left rule in Gallium's coordinates (y down), so a column centre exactly at row
 * boundary k of an x-major line draws row k (k <= y < k + 1, the point counts as below the
 * line), and a row centre exactly at column boundary k of a y-major line draws column k - 1
 * (k - 1 < x <= k, the point counts as right of it).  Measured on the raw host: the line from
 * window (2.5, 9.75) to (26.5, 12.75) is at y = 10 exactly at column 4's centre and draws
 * row 10; its transpose draws column 9 in row 4 (seed 59755: a column centre on a row
 * boundary of the whole line, which every placement's piece missed by a little). */
static double line_side(const double a[2], const double b[2], double cx, double cy, int major,
                        double snap)
{
    double d = side(a, b, cx, cy, snap);
    if (d != 0)
        return d;
    return major == 0 ? -(b[0] - a[0]) : -(b[1] - a[1]);
}

/* Does the piece q1-q2 of the line a-b pick another row than a-b in some column over its
 * first `part` (0..1] from q1 (or column per row, y-major)?  The decision points are the
 * column centres at integer rows, a point on a line taking the side the host gives it
 * (line_side). */
static bool line_piece_flips(const double a[2], const double b[2], const double q1[2],
                             const double q2[2], int major, double part, double snap)
{
    int minor = 1 - major;
    double dq = q2[major] - q1[major];
    if (dq == 0)
        return false;
    double end = q1[major] + part * dq;
    double lo = fmin(q1[major], end), hi = fmax(q1[major], end);
    for (double m = ceil(lo - 0.5) + 0.5; m <= hi; m += 1) {
        double y = q1[minor] + (m - q1[major]) / dq * (q2[minor] - q1[minor]);
        for (double k = floor(y) - 1; k <= y + 1; k += 1) {
            double p[2];
            p[major] = m;
            p[minor] = k;
            double d1 = line_side(a, b, p[0], p[1], major, snap);
            double d2 = line_side(q1, q2, p[0], p[1], major, snap);
            if ((d1 > 0) != (d2 > 0))
                return true;
        }
    }
    return false;
}

/* The host's major axis of a segment (llvmpipe: x when |dx| >= |dy|); a piece of a nearly
 * diagonal segment may have the other one, and other pixels. */
static int line_major(const double a[2], const double b[2])
{
    return fabs(b[0] - a[0]) >= fabs(b[1] - a[1]) ? 0 : 1;
}

/* Where the line a-b (travelling `dir` along `major`) leaves the diamond of column centre
 * mc's pixel, along the major axis; no diamond met: mc itself. */
static double diamond_exit(const double a[2], const double b[2], int major, double dir, double mc)
{
    int minor = 1 - major;
    double slope = (b[minor] - a[minor]) / (b[major] - a[major]);
    double y = a[minor] + (mc - a[major]) * slope, d = y - (floor(y) + 0.5);
    if (fabs(d) >= 0.5)
        return mc;
    double lo = 0, hi = 0.5;               /* t + |d + slope dir t| grows with t: bisect */
    for (int i = 0; i < 40; i++) {
        double t = 0.5 * (lo + hi);
        *(t + fabs(d + slope * dir * t) < 0.5 ? &lo : &hi) = t;
    }
    return mc + dir * hi;
}

/* The window position of edge point u, not rounded (the host's float position, as near as
 * double computes it); false behind the eye. */
static bool edge_grid(const struct clip_window *w, const float *pa, const float *pb, double u,
                      double out[2])
{
    float p[4];
    double c[4];
    for (int i = 0; i < 4; i++)
        p[i] = (float)((double)pa[i] + u * ((double)pb[i] - (double)pa[i]));
    to_clip(w, p, c);
    return clip_to_point(w, c, out);
}

/* The host's window position of the end of segment pa-pb at pa (the whole segment's, cut
 * where the host clips it), as Mesa's draw module computes it in float: both vertices' clip
 * coordinates in float (host_clip_float, as device_xy), the cut of each plane the end is outside of at
 * t = d0 / (d0 - d1) and pa + t (pb - pa) (draw_pipe_clip.c, do_clip_line and interp), then
 * the viewport in float.  A cut end computed in double lands up to a float ulp from the host's,
 * which matters only when it is at a rounding tie of the 1/256 grid (seed 29240: the host's
 * cut end is y = 3678.5 / 256 exactly, double gave 5.4e-7 px more).  False behind the eye or
 * nothing visible. */
static bool host_line_end(const struct clip_window *w, const float *pa, const float *pb,
                          double out[2])
{
    float c[2][4];
    host_clip_float(w, pa, c[0]);
    host_clip_float(w, pb, c[1]);
    float t = 0;
    for (int plane = 0; plane < 6; plane++) {
        int axis = plane / 2;
        float sign = plane & 1 ? -1.0f : 1.0f;
        float d0 = c[0][3] + sign * c[0][axis], d1 = c[1][3] + sign * c[1][axis];
        if (d0 < 0 && d1 < 0)
            return false;
        if (d0 < 0)
            t = fmaxf(t, d0 / (d0 - d1));
    }
    float p[4];
    for (int r = 0; r < 4; r++)
        p[r] = t > 0 ? c[0][r] + t * (c[1][r] - c[0][r]) : c[0][r];
    if (!(p[3] > 0))
        return false;
    float oow = 1.0f / p[3];
    for (int i = 0; i < 2; i++) {
        float scale = (float)(0.5 * w->viewport[2 + i]);
        float x = p[i] * oow;
        x = x * scale;
        out[i] = (double)(x + (float)(w->viewport[i] + 0.5 * w->viewport[2 + i]));
    }
    return true;
}

/* A line end's coordinate (axis 0 x, 1 y) rounded to the grid as llvmpipe's line setup
 * rounds it: subpixel_snap(v - 0.5), (int)(f + 0.5f) for f >= 0 and (int)(f - 0.5f) below, so
 * a tie goes up (away from zero); in y in Gallium's coordinates, which run down from the
 * framebuffer's top (the viewport's y scale negative), so a tie in GL's y goes down (below
 * the framebuffer's top half pixel it would go up; not modelled).  Measured on the raw host
 * (a line from window (0, y0) to (21.888, 11.84), column 20 rows 11/12; and transposed): at
 * y0 = 3678.5 / 256 exactly the host takes 3678, at x0 = 3678.5 / 256 it takes 3679;
 * nearbyint would take 3678 for both. */
static double host_snap(double v, int axis, double snap)
{
    double a = v * snap - 0.5 * snap;
    double r = axis == 1 ? ceil(a - 0.5) : a >= 0 ? floor(a + 0.5) : ceil(a - 0.5);
    return (r + 0.5 * snap) / snap;
}

static float line_sign(float x)
{
    return x > 0 ? 1.0f : x < 0 ? -1.0f : 0.0f;
}

/* The points a width-1 segment v1-v2 is rasterized between by llvmpipe's line setup
 * (lp_setup_line.c, learnt from): its parallelogram's long sides run half a pixel either side
 * of the line through them.  Each end is moved along the line, to the pixel boundary, where
 * the diamond exit rule (GL 1.3 3.4.1) wants its pixel drawn and the plain parallelogram
 * would not draw it (or the reverse), computed in float from the float window positions, and
 * only then rounded to the grid: so the line the columns are decided by runs between those
 * rounded points, not between the rounded ends (seed 30333: a piece ending at a split point
 * moved its end and picked another column 2 px away). */
static void line_ends(const double p1[2], const double p2[2], double snap, double c1[2],
                      double c2[2])
{
    float v1[2] = { (float)p1[0], (float)p1[1] }, v2[2] = { (float)p2[0], (float)p2[1] };
    float dx = v1[0] - v2[0], dy = v1[1] - v2[1];
    float x1d = v1[0] - floorf(v1[0]) - 0.5f, y1d = v1[1] - floorf(v1[1]) - 0.5f;
    float x2d = v2[0] - floorf(v2[0]) - 0.5f, y2d = v2[1] - floorf(v2[1]) - 0.5f;
    float off1[2] = { 0, 0 }, off2[2] = { 0, 0 };
    bool xmaj = fabsf(dx) >= fabsf(dy);
    int M = xmaj ? 0 : 1, m = 1 - M;          /* major, minor axis */
    float dM = xmaj ? dx : dy, dm = xmaj ? dy : dx, slope = dm / dM;
    float aM = xmaj ? x1d : y1d, am = xmaj ? y1d : x1d, bM = xmaj ? x2d : y2d;
    float bm = xmaj ? y2d : x2d;
    if (bm == -0.5f && dm < 0.0f)
        bm = 0.5f;
    bool ds, de;
    if (fabsf(aM) + fabsf(am) < 0.5f)
        ds = true;
    else if (xmaj ? line_sign(aM) == line_sign(-dM) : line_sign(-aM) == line_sign(dM))
        ds = false;
    else if (xmaj ? line_sign(-am) != line_sign(dm) : line_sign(am) != line_sign(-dm))
        ds = true;
    else {
        float in = (v1[m] - floorf(v1[m])) + aM * slope;
        ds = in < 1.0f && in > 0.0f;
    }
    if (fabsf(bM) + fabsf(bm) < 0.5f)
        de = false;
    else if (xmaj ? line_sign(bM) != line_sign(-dM) : line_sign(-bM) != line_sign(dM))
        de = false;
    else if (xmaj ? line_sign(-bm) == line_sign(dm) : line_sign(bm) == line_sign(-dm))
        de = true;
    else {
        float in = (v2[m] - floorf(v2[m])) + bM * slope;
        de = in < 1.0f && (xmaj ? in > 0.0f : in >= 0.0f);
    }
    /* v1's end and v2's end, whichever way the line runs along the major axis. */
    bool back = xmaj ? dx < 0.0f : dy > 0.0f, ws, we;
    if (xmaj) {
        ws = back ? x1d <= 0.f : x1d > 0.f;
        we = back ? x2d > 0.f : x2d <= 0.f;
    } else {                                    /* GL's bottom-left fill convention */
        ws = back ? y1d >= 0.f : y1d < 0.f;
        we = back ? y2d < 0.f : y2d >= 0.f;
    }
    if (ws != ds)
        off1[M] = -aM + (xmaj ? (back ? -0.5f : 0.5f) : (back ? 0.5f : -0.5f));
    if (we != de)
        off2[M] = -bM + (xmaj ? (back ? -0.5f : 0.5f) : (back ? 0.5f : -0.5f));
    off1[m] = off1[M] * slope;
    off2[m] = off2[M] * slope;
    for (int i = 0; i < 2; i++) {
        c1[i] = host_snap((double)(v1[i] + off1[i]), i, snap);
        c2[i] = host_snap((double)(v2[i] + off2[i]), i, snap);
    }
}

/* The split points u[0..m-1] (increasing) of the segment pa-pb, placed as above. */
static void place_on_segment(const struct clip_window *w, const float *pa, const float *pb,
                             double *u, size_t m)
{
    double A[2], B[2], ca[4], cb[4], vis_lo, vis_hi;
    if (!visible_part(w, pa, pb, &vis_lo, &vis_hi, A, B))
        return;
    to_clip(w, pa, ca);
    to_clip(w, pb, cb);
    int major = line_major(A, B);
    double len = B[major] - A[major], dir = len > 0 ? 1 : -1, g = 1 / w->snap;
    if (len == 0)
        return;
    double Af[2], Bf[2], HA[2], HB[2];           /* the host's ends, not rounded; its line */
    if (!edge_grid(w, pa, pb, vis_lo, Af) || !edge_grid(w, pa, pb, vis_hi, Bf))
        return;
    double hA[2], hB[2];
    if (!host_line_end(w, pa, pb, hA) || !host_line_end(w, pb, pa, hB))
        return;
    line_ends(hA, hB, w->snap, HA, HB);
    double prev[2] = { A[0], A[1] }, prevf[2] = { Af[0], Af[1] }, prev_u = vis_lo;
    for (size_t k = 0; k < m; k++) {
        double P[2], N[2], next_u = k + 1 < m ? fmin(u[k + 1], vis_hi) : vis_hi;
        if (!(u[k] > vis_lo && u[k] < vis_hi))
            continue;                     /* clipped away with its piece (emit_segment) */
        if (!edge_window(w, pa, pb, u[k], P))
            return;
        if (next_u < vis_hi ? !edge_window(w, pa, pb, next_u, N) : (N[0] = B[0], N[1] = B[1], false))
            return;
        /* The columns before and after the boundary, and the interval their exits leave. */
        double c1 = dir > 0 ? floor(P[major] - 0.5) + 0.5 : ceil(P[major] - 0.5) + 0.5;
        double lo = diamond_exit(A, B, major, dir, c1) + 2 * g * dir;
        double hi = diamond_exit(A, B, major, dir, c1 + dir) - 2 * g * dir;
        double t0 = (P[major] - lo) * dir < 0 ? lo : (P[major] - hi) * dir > 0 ? hi : P[major];
        t0 = nearbyint(t0 * w->snap) / w->snap;
        /* Pass 1, only when pass 0 finds nothing and a next point follows: its piece to
         * the next point judged as if that point lay on the host's line (not rounded), since
         * the next point, placed after, may move to where the piece agrees; it is checked
         * whole then (seed 42572: a column centre 0.0002 px above a row boundary of the host's
         * line, 0.36 of the way along a piece both of whose unplaced ends round below it, so
         * neither point found a place while the other stayed put). */
        bool found = false;
        for (int pass = 0; pass < (k + 1 < m ? 2 : 1) && !found; pass++) {
            for (int j = 0; j <= 512; j++) {
                double t = t0 + (j & 1 ? 1 : -1) * ((j + 1) / 2) * g * dir;
                if ((t - lo) * dir < 0 || (t - hi) * dir > 0)
                    continue;
                double v = u_at(w, ca, cb, major, t), Pf[2], Nf[2], q[4][2];
                if (!(v > prev_u && v < next_u) || !edge_window(w, pa, pb, v, P) ||
                    !edge_grid(w, pa, pb, v, Pf) || !edge_grid(w, pa, pb, next_u, Nf))
                    continue;
                /* The piece to the next point only on its half near this one: the next point
                 * is placed after, as this one with the piece behind it checked whole.  Each
                 * line as the host's line setup draws it (line_ends). */
                line_ends(prevf, Pf, w->snap, q[0], q[1]);
                line_ends(Pf, Nf, w->snap, q[2], q[3]);
                if (pass == 1) {
                    double f = (Nf[major] - HA[major]) / (HB[major] - HA[major]);
                    q[3][major] = Nf[major];
                    q[3][1 - major] = HA[1 - major] + f * (HB[1 - major] - HA[1 - major]);
                }
                if (line_major(prev, P) == major && line_major(P, N) == major &&
                    !line_piece_flips(HA, HB, q[0], q[1], major, 1, w->snap) &&
                    !line_piece_flips(HA, HB, q[2], q[3], major, k + 1 < m ? 0.5 : 1, w->snap)) {
                    u[k] = v;
                    found = true;
                    break;
                }
            }
        }
        prev_u = u[k];
        if (!edge_window(w, pa, pb, u[k], prev) || !edge_grid(w, pa, pb, u[k], prevf))
            return;
    }
}

static bool emit_segment(struct clip_build *b, const struct clip_draw *d, size_t i0, size_t i1)
{
    size_t seg[2] = { i0, i1 };
    struct clip_vclass c[2] = { d->cls[i0], d->cls[i1] };
    bool centre[CLIP_MAX_UNITS];
    for (unsigned k = 0; k < b->nunits; k++)
        centre[k] = all_zero(b, d, seg, 2, k);
    set_tie_ok(b, d, seg, 0, 2);
    signed char face[CLIP_MAX_PLANES + 1][CLIP_MAX_UNITS];
    if (uniform(b, c, 2, face[0])) {
        for (unsigned k = 0; k < b->nunits; k++)
            if (face[0][k] < 0)
                face[0][k] = (signed char)cs_cube_select_f(vdir(b, d, i0) + 3 * k, NULL, NULL);
        struct clip_run *r = get_run(b, CLIP_HOST, GL_LINES, face[0]);
        return r && push_orig(b, d, r, i0, centre, -1) && push_orig(b, d, r, i1, centre, -1);
    }
    double u[CLIP_MAX_PLANES + 2];
    size_t m = clip_split_segment(b->nunits, vdir(b, d, i0), vdir(b, d, i1), u + 1, face);
    u[0] = 0;
    u[m + 1] = 1;
    /* The part the host draws (visible_part): clipped here, so that every piece ends where
     * the host cuts the whole segment, not where it would cut the piece, and the split
     * points placed against the line between the host's clip points (seed 12762: a segment
     * from beyond x = -w and y = -w through the near plane; placed against its own ends, a
     * piece picked another pixel in row 12, so Mesa 22.3's llvmpipe clips segments in x
     * and y as well). */
    double lo = 0, hi = 1, A[2], B[2];
    if (d->window && !visible_part(d->window, d->v[i0].pos, d->v[i1].pos, &lo, &hi, A, B))
        lo = 0, hi = 1;                   /* nothing visible: the host clips it all */
    if (d->window)
        place_on_segment(d->window, d->v[i0].pos, d->v[i1].pos, u + 1, m);
    /* A segment is the triangle (i0, i1, i1) for the recipes: provoking vertex i1. */
    size_t tri[3] = { i0, i1, i1 };
    for (size_t k = 0; k <= m; k++) {
        if (u[k + 1] <= lo || u[k] >= hi)
            continue;
        struct clip_run *r = get_run(b, CLIP_CPU, GL_LINES, face[k]);
        if (!r)
            return false;
        for (int end = 0; end < 2; end++) {
            double t = end ? fmin(u[k + 1], hi) : fmax(u[k], lo);
            struct clip_recipe rc = { .kind = CLIP_V_EDGE, .a = 0, .b = 1, .u = t };
            rc.w[0] = 1 - t;
            rc.w[1] = t;
            if (t == 0 || t == 1)
                rc = (struct clip_recipe){ .kind = CLIP_V_ORIG, .a = t == 0 ? 0 : 1 };
            if (!push_gen(b, d, r, tri, &rc, centre, 1, i1))
                return false;
        }
    }
    return true;
}

static bool emit_point(struct clip_build *b, const struct clip_draw *d, size_t i)
{
    signed char face[CLIP_MAX_UNITS];
    bool centre[CLIP_MAX_UNITS];
    for (unsigned k = 0; k < b->nunits; k++) {
        centre[k] = all_zero(b, d, &i, 1, k);
        face[k] = (signed char)cs_cube_select_f(vdir(b, d, i) + 3 * k, NULL, NULL);
    }
    set_tie_ok(b, d, &i, 0, 1);
    struct clip_run *r = get_run(b, CLIP_HOST, GL_POINTS, face);
    return r && push_orig(b, d, r, i, centre, -1);
}

/* ------------------------------------------------------------------------------------------ */
/* The primitives of each mode, as the host decomposes them */

struct walk {
    struct clip_build *b;
    const struct clip_draw *d;
    unsigned char *mark;              /* marking pass: vertices of CPU primitives */
    size_t count;
};

static bool tri_p(struct walk *w, size_t a, size_t b, size_t c, unsigned char ea,
                  unsigned char eb, unsigned char ec, size_t prov)
{
    size_t t[3] = { a, b, c };
    if (w->mark) {
        signed char face[CLIP_MAX_UNITS];
        if (!uniform_tri(w->b, w->d, t, face) || (w->b->flat && prov != c)) {
            w->mark[a] = w->mark[b] = w->mark[c] = w->mark[prov] = 1;
            w->count++;
        }
        return true;
    }
    unsigned char e[3] = { ea, eb, ec };
    w->b->facing = facing(w->d, a, b, c);
    return emit_triangle(w->b, w->d, t, e, prov);
}

static bool tri(struct walk *w, size_t a, size_t b, size_t c, unsigned char ea,
                unsigned char eb, unsigned char ec)
{
    return tri_p(w, a, b, c, ea, eb, ec, c);
}

static bool seg(struct walk *w, size_t a, size_t b)
{
    if (w->mark) {
        struct clip_vclass cl[2] = { w->d->cls[a], w->d->cls[b] };
        signed char face[CLIP_MAX_UNITS];
        if (!uniform(w->b, cl, 2, face)) {
            w->mark[a] = w->mark[b] = 1;
            w->count++;
        }
        return true;
    }
    w->b->facing = 1;
    return emit_segment(w->b, w->d, a, b);
}

/* The vertices first..first+count-1 as one original primitive of `mode`, if no plane crosses
 * them (returns true and *done).  In the marking pass nothing is recorded for it. */
static bool whole(struct walk *w, GLenum mode, size_t first, size_t count, bool *done)
{
    struct clip_build *b = w->b;
    const struct clip_draw *d = w->d;
    signed char face[CLIP_MAX_UNITS];
    *done = uniform_range(b, d, first, count, face);
    if (!*done || w->mark)
        return true;
    bool centre[CLIP_MAX_UNITS];
    uint32_t zero;
    set_tie_ok_zero(b, d, NULL, first, count, &zero);
    for (unsigned k = 0; k < b->nunits; k++) {
        if (face[k] < 0)
            face[k] = (signed char)cs_cube_select_f(vdir(b, d, first) + 3 * k, NULL, NULL);
        centre[k] = zero >> (4 * k + 3) & 1u;
    }
    b->facing = count >= 3 ? facing(d, first, first + 1, first + 2) : 1;
    struct clip_run *r = get_run(b, CLIP_HOST, mode, face);
    if (!r || !grow((void **)&r->v, &r->cap, r->n + count, sizeof *r->v))
        return false;
    for (size_t i = first; i < first + count; i++)     /* (the usual primitive: inlined) */
        put_orig_inline(b, d, r, &r->v[r->n++], i, centre, -1);
    return true;
}

static unsigned char ef(const struct clip_draw *d, size_t i)
{
    return d->v[i].edge != 0;
}

static bool walk_independent(struct walk *w)
{
    const struct clip_draw *d = w->d;
    bool done;
    size_t n = d->n;
    switch (d->mode) {
    case GL_POINTS:
        w->b->facing = 1;
        for (size_t i = 0; i < n; i++)
            if (!w->mark && !emit_point(w->b, d, i))
                return false;
        return true;
    case GL_LINES:
        for (size_t i = 0; i + 1 < n; i += 2)
            if (!whole(w, GL_LINES, i, 2, &done) || (!done && !seg(w, i, i + 1)))
                return false;
        return true;
    case GL_TRIANGLES:
        for (size_t i = 0; i + 2 < n; i += 3)
            if (coincident_corners(w->b, d, (const size_t[3]){ i, i + 1, i + 2 }))
                continue;
            else if (!whole(w, GL_TRIANGLES, i, 3, &done) ||
                (!done && !tri(w, i, i + 1, i + 2, ef(d, i), ef(d, i + 1), ef(d, i + 2))))
                return false;
        return true;
    case GL_QUADS:
        /* A quad inside one face stays a quad (clip.c makes sure the host splits the run as it
         * would have split this draw); the others become triangles split as the host splits
         * this draw's quads (see clip_build.h). */
        for (size_t i = 0; i + 3 < n; i += 4) {
            if (!whole(w, GL_QUADS, i, 4, &done))
                return false;
            if (done)
                continue;
            bool ok = d->quad_diag02
                          ? tri_p(w, i, i + 1, i + 2, ef(d, i), ef(d, i + 1), 0, i + 3) &&
                                tri_p(w, i, i + 2, i + 3, 0, ef(d, i + 2), ef(d, i + 3), i + 3)
                          : tri(w, i, i + 1, i + 3, ef(d, i), 0, ef(d, i + 3)) &&
                                tri(w, i + 1, i + 2, i + 3, ef(d, i + 1), ef(d, i + 2), 0);
            if (!ok)
                return false;
        }
        return true;
    }
    return true;
}

/* Strip triangle i has two equal vertex positions (strips joined by repeated vertices, as
 * emu_geom_eval.c joins a mesh's rows): its window area is exactly zero, so in polygon mode
 * FILL it makes no fragment, and splitting it would only make slivers.  In LINE and POINT
 * modes its edges and vertices are drawn: it is kept. */
static bool degenerate(const struct walk *w, size_t i)
{
    return coincident_corners(w->b, w->d, (const size_t[3]){ i, i + 1, i + 2 });
}

/* Strip triangle i in the host's order: (i, i+1, i+2), odd i (i+1, i, i+2). */
static bool strip_tri(struct walk *w, size_t i)
{
    return i & 1 ? tri(w, i + 1, i, i + 2, 1, 1, 1) : tri(w, i, i + 1, i + 2, 1, 1, 1);
}

static bool walk_strip_mark(struct walk *w)
{
    for (size_t i = 0; i + 2 < w->d->n; i++)
        if (!degenerate(w, i) && !strip_tri(w, i))
            return false;
    return true;
}

/* What a strip triangle that needs no split is drawn with: its faces, facing and zero
 * directions (emit_triangle's choices); false if it needs the split. */
struct strip_key {
    signed char face[CLIP_MAX_UNITS];
    bool centre[CLIP_MAX_UNITS];
    unsigned char facing;
};

static bool strip_whole(struct walk *w, size_t i, struct strip_key *k)
{
    struct clip_build *b = w->b;
    const struct clip_draw *d = w->d;
    size_t t[3] = { i & 1 ? i + 1 : i, i & 1 ? i : i + 1, i + 2 };
    memset(k, 0, sizeof *k);
    if (degenerate(w, i) || !uniform_tri(b, d, t, k->face))
        return false;
    for (unsigned u = 0; u < b->nunits; u++) {
        if (k->face[u] < 0)
            k->face[u] = (signed char)cs_cube_select_f(vdir(b, d, t[0]) + 3 * u, NULL, NULL);
        k->centre[u] = all_zero(b, d, t, 3, u);
    }
    k->facing = facing(d, t[0], t[1], t[2]);
    return true;
}

/* Strip vertices first .. first + count - 1 (first even) as one strip of a HOST run. */
static bool emit_substrip(struct walk *w, size_t first, size_t count, const struct strip_key *k)
{
    struct clip_build *b = w->b;
    b->facing = k->facing;
    struct clip_run *r = get_run(b, CLIP_HOST, GL_TRIANGLE_STRIP, k->face);
    size_t need = r && r->n && !r->nstrip ? 2 : 1;    /* a whole strip there already */
    if (!r || !grow((void **)&r->v, &r->cap, r->n + count, sizeof *r->v))
        return false;
    if (r->nstrip + need > r->cap_strip) {
        size_t cap = r->cap_strip, cap2 = r->cap_strip;
        if (!grow((void **)&r->first, &cap, r->nstrip + need, sizeof *r->first) ||
            !grow((void **)&r->count, &cap2, r->nstrip + need, sizeof *r->count))
            return false;
        r->cap_strip = cap;               /* both grow alike from the same capacity */
    }
    if (need == 2) {
        r->first[0] = 0;
        r->count[r->nstrip++] = (GLsizei)r->n;
    }
    r->first[r->nstrip] = (GLint)r->n;
    r->count[r->nstrip++] = (GLsizei)count;
    set_tie_ok(b, w->d, NULL, first, count);
    for (size_t i = first; i < first + count; i++)
        put_orig(b, w->d, r, &r->v[r->n++], i, k->centre, -1);
    return true;
}

/* A strip that needs some splitting: each maximal sequence of consecutive triangles with the
 * same strip_key goes as a sub-strip from its first even vertex on (an odd first triangle and
 * a lone triangle as triangles, as the others). */
static bool walk_strip(struct walk *w)
{
    size_t n = w->d->n;
    for (size_t i = 0; i + 2 < n;) {
        struct strip_key k, k2;
        if (!strip_whole(w, i, &k)) {
            if (!degenerate(w, i) && !strip_tri(w, i))
                return false;
            i++;
            continue;
        }
        size_t j = i + 1;
        while (j + 2 < n && strip_whole(w, j, &k2) && memcmp(&k, &k2, sizeof k) == 0)
            j++;
        size_t s = i;
        if ((s & 1) && !strip_tri(w, s++))
            return false;
        if (j - s >= 2 ? !emit_substrip(w, s, j - s + 2, &k) : j - s == 1 && !strip_tri(w, s))
            return false;
        i = j;
    }
    return true;
}

static bool walk_connected(struct walk *w)
{
    const struct clip_draw *d = w->d;
    size_t n = d->n;
    bool done;
    static const size_t min_count[] = {
        [GL_LINE_LOOP] = 2, [GL_LINE_STRIP] = 2, [GL_TRIANGLE_STRIP] = 3,
        [GL_TRIANGLE_FAN] = 3, [GL_QUAD_STRIP] = 4, [GL_POLYGON] = 3,
    };
    if (n < min_count[d->mode])
        return true;
    size_t count = d->mode == GL_QUAD_STRIP ? n & ~(size_t)1 : n;
    if (!whole(w, d->mode, 0, count, &done))
        return false;
    if (done)
        return true;
    switch (d->mode) {
    case GL_LINE_LOOP:
    case GL_LINE_STRIP:
        for (size_t i = 0; i + 1 < n; i++)
            if (!seg(w, i, i + 1))
                return false;
        return d->mode == GL_LINE_STRIP || seg(w, n - 1, 0);
    case GL_TRIANGLE_STRIP:
        return w->mark ? walk_strip_mark(w) : walk_strip(w);
    case GL_TRIANGLE_FAN:
        for (size_t i = 0; i + 2 < n; i++)
            if (!tri(w, 0, i + 1, i + 2, 1, 1, 1))
                return false;
        return true;
    case GL_QUAD_STRIP:
        for (size_t i = 0; i + 3 < n; i += 2) {
            bool ok = d->strip_013 ? tri(w, i, i + 1, i + 3, 1, 1, 0) &&
                                         tri(w, i + 2, i, i + 3, 1, 0, 1)
                                   : tri(w, i + 2, i, i + 3, 1, 0, 1) &&
                                         tri(w, i, i + 1, i + 3, 1, 1, 0);
            if (!ok)
                return false;
        }
        return true;
    case GL_POLYGON:
        for (size_t i = 0; i + 2 < n; i++)
            if (!tri(w, i + 1, i + 2, 0, ef(d, i + 1), i + 3 == n ? ef(d, n - 1) : 0,
                     i == 0 ? ef(d, 0) : 0))
                return false;
        return true;
    }
    return true;
}

static bool walk(struct walk *w)
{
    switch (w->d->mode) {
    case GL_POINTS:
    case GL_LINES:
    case GL_TRIANGLES:
    case GL_QUADS:
        return walk_independent(w);
    case GL_LINE_LOOP:
    case GL_LINE_STRIP:
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN:
    case GL_QUAD_STRIP:
    case GL_POLYGON:
        return walk_connected(w);
    }
    return true;                           /* not a GL 1.x mode: nothing to draw */
}

size_t clip_build_mark(struct clip_build *b, const struct clip_draw *d, unsigned char *mark)
{
    struct walk w = { b, d, mark, 0 };
    walk(&w);
    return w.count;
}

bool clip_build_run(struct clip_build *b, const struct clip_draw *d)
{
    b->nrun = 0;
    b->run = b->pool;
    b->any_cpu = false;
    b->last = NULL;
    b->facing = 1;
    b->memo_live = false;
    memset(b->tie_ok, 7, sizeof b->tie_ok);
    if (d->window && !b->edge_memo)
        b->edge_memo = calloc((size_t)1 << CLIP_EDGE_MEMO_BITS, sizeof *b->edge_memo);
    if (b->edge_memo && ++b->edge_stamp == 0) {
        memset(b->edge_memo, 0, ((size_t)1 << CLIP_EDGE_MEMO_BITS) * sizeof *b->edge_memo);
        b->edge_stamp = 1;
    }
    if (b->nunits == 1 && d->rep && d->n <= UINT32_MAX) {
        size_t cap = b->cap_memo;
        if (grow((void **)&b->memo, &cap, d->n, sizeof *b->memo)) {
            if (cap != b->cap_memo || ++b->memo_stamp == 0) {
                memset(b->memo, 0, cap * sizeof *b->memo);
                b->memo_stamp = 1;
            }
            b->cap_memo = cap;
            b->memo_live = true;
        }
    }
    struct walk w = { b, d, NULL, 0 };
    bool ok = walk(&w);
    b->memo_live = false;
    return ok;
}
