/* SPDX-License-Identifier: MIT */
/** \file test_clip_split.c — the splitter partitions each triangle into pieces whose directions lie in their faces, and neighbours agree bit for bit on their shared edge.
 *
 * EXT_texture_cube_map, 3.8.10: "the interpolated per-fragment (s,t,r) selects one of the cube
 * map face's 2D image based on the largest magnitude coordinate direction".  The clip backend
 * draws each piece with one face, so the properties checked on thousands of random and
 * adversarial triangles (ties, zeros, corners, one-ulp perturbations, extreme magnitudes,
 * edges lying in a boundary plane; one, two and three cube units) are:
 *   - the pieces cover the triangle exactly once (areas sum to the triangle's; every sample
 *     point lies in one piece, never strictly inside two);
 *   - every piece keeps the triangle's winding;
 *   - every sample point and every vertex of a piece has a direction in the piece's face
 *     region (core's half-spaces, within rounding);
 *   - no NaN or infinity in any recipe;
 *   - two triangles sharing an edge produce bit-identical vertices on it, and a neighbour
 *     whose vertices are all strictly inside one face produces none;
 *   - segments split where the face changes and nowhere else.
 */
#include "clip_split.h"
#include "cs_core.h"

#include "check.h"

#include <math.h>
#include <stdlib.h>

#define NDIR (3 * CLIP_MAX_UNITS)

/* ---- direction generators ---- */

static const float tie_values[] = { -2, -1, -0.5f, -0.0f, 0.0f, 0.5f, 1, 2 };

static float gen_component(struct rng *r, int family)
{
    switch (family) {
    case 0: return rng_sym(r);
    case 1: return tie_values[rng_below(r, 8)];
    case 2: {
        float t = tie_values[rng_below(r, 8)];
        int k = rng_below(r, 3);
        return k == 0 ? t : nextafterf(t, k == 1 ? INFINITY : -INFINITY);
    }
    default: {
        float m = ldexpf((float)(0.5 + rng_unit(r)), rng_below(r, 240) - 140);
        return rng_below(r, 2) ? m : -m;
    }
    }
}

/* A direction near a random point of a face boundary or a corner, at scale `eps`. */
static void gen_near_boundary(struct rng *r, float d[3], float eps)
{
    float c[3] = { rng_sym(r), rng_sym(r), rng_sym(r) };
    int a = rng_below(r, 3), b = (a + 1 + rng_below(r, 2)) % 3;
    float m = 1.0f + (float)rng_unit(r);
    c[a] = rng_below(r, 2) ? m : -m;
    c[b] = rng_below(r, 2) ? m : -m;
    if (rng_below(r, 4) == 0)
        c[3 - a - b] = rng_below(r, 2) ? m : -m;   /* a corner */
    for (int i = 0; i < 3; i++)
        d[i] = c[i] + eps * rng_sym(r);
}

/* Families 0 (uniform), 4 (small triangles at a face boundary or corner, down to 2^-23) and
 * 5 (an edge lying in a boundary plane) are what geometry gives; 1, 2, 3 and 6 (exact ties,
 * ties one ulp off, magnitudes 2^-140..2^100 mixed, zero vectors) are adversarial. */
static bool regular_family(int family)
{
    return family == 0 || family == 4 || family == 5;
}

static long singular_mismatches, regular_fallbacks;

/* Three vertices' directions for nunits units; returns the family drawn from. */
static int gen_triangle(struct rng *r, unsigned nunits, float dir[3][NDIR])
{
    int family = rng_below(r, 7);
    float eps = ldexpf(1.0f, -rng_below(r, 24));
    for (unsigned u = 0; u < nunits; u++)
        for (int k = 0; k < 3; k++) {
            float *d = &dir[k][3 * u];
            if (family < 4)
                for (int i = 0; i < 3; i++)
                    d[i] = gen_component(r, family);
            else if (family == 4)
                gen_near_boundary(r, d, eps);
            else if (family == 5) {            /* an edge lying in a boundary plane */
                gen_near_boundary(r, d, k < 2 ? 0 : eps);
                if (k == 1) {
                    for (int i = 0; i < 3; i++)
                        d[i] = dir[0][3 * u + i] * (float)(0.25 + rng_unit(r));
                }
            } else {                           /* some zero vectors */
                for (int i = 0; i < 3; i++)
                    d[i] = rng_below(r, 3) ? rng_sym(r) : (rng_below(r, 2) ? 0.0f : -0.0f);
                if (rng_below(r, 3) == 0)
                    d[0] = d[1] = d[2] = 0;
            }
        }
    for (int k = 0; k < 3; k++)
        clip_sanitize(nunits, dir[k]);
    return family;
}

/* ---- geometry in barycentric space: a point is (w1, w2) ---- */

static double cross2(const double *o, const double *a, const double *b)
{
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

static double piece_area(const struct clip_split *s, const struct clip_piece *p)
{
    double area = 0, o[2] = { s->v[s->poly[p->first]].w[1], s->v[s->poly[p->first]].w[2] };
    for (unsigned k = 1; k + 1 < p->count; k++) {
        const double *wa = s->v[s->poly[p->first + k]].w, *wb = s->v[s->poly[p->first + k + 1]].w;
        double a[2] = { wa[1], wa[2] }, b[2] = { wb[1], wb[2] };
        area += 0.5 * cross2(o, a, b);
    }
    return area;
}

static double seg_distance(const double a[2], const double b[2], const double p[2])
{
    double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/* Where pt lies relative to the piece: > 0 inside (the distance to its boundary), < 0 outside
 * (minus that distance).  Winding number, so slivers and near-collinear runs of vertices do
 * not matter. */
static double piece_inside(const struct clip_split *s, const struct clip_piece *p, const double pt[2])
{
    double dist = INFINITY;
    int wind = 0;
    for (unsigned k = 0; k < p->count; k++) {
        const double *wa = s->v[s->poly[p->first + k]].w;
        const double *wb = s->v[s->poly[p->first + (k + 1) % p->count]].w;
        double a[2] = { wa[1], wa[2] }, b[2] = { wb[1], wb[2] };
        double d = seg_distance(a, b, pt);
        if (d < dist)
            dist = d;
        if (a[1] <= pt[1] && b[1] > pt[1] && cross2(a, b, pt) > 0)
            wind++;
        else if (a[1] > pt[1] && b[1] <= pt[1] && cross2(a, b, pt) < 0)
            wind--;
    }
    return wind ? dist : -dist;
}

/* How far d lies outside the region of `face` (0 if inside), relative to `scale`. */
static double region_violation(int face, const double d[3], double scale)
{
    struct cs_halfspace hs[4];
    cs_cube_face_halfspaces(face, hs);
    double worst = 0;
    for (int k = 0; k < 4; k++) {
        double v = -cs_halfspace_eval_d(&hs[k], d);
        if (v > worst)
            worst = v;
    }
    return scale > 0 ? worst / scale : worst;
}

static void dir_at(const float dir[3][NDIR], unsigned u, const double w[3], double d[3])
{
    for (int i = 0; i < 3; i++)
        d[i] = w[0] * dir[0][3 * u + i] + w[1] * dir[1][3 * u + i] + w[2] * dir[2][3 * u + i];
}

static double dir_scale(const float dir[3][NDIR], unsigned u)
{
    double s = 0;
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            s += fabs(dir[k][3 * u + i]);
    return s;
}

/* ---- the checks on one triangle ---- */

static void check_recipes(const struct clip_split *s)
{
    for (size_t i = 0; i < s->nv; i++) {
        const struct clip_recipe *r = &s->v[i];
        double sum = r->w[0] + r->w[1] + r->w[2];
        CHECK(isfinite(sum) && isfinite(r->u), "vertex %zu has non-finite weights", i);
        CHECK(fabs(sum - 1) < 1e-12, "vertex %zu weights sum to %.17g", i, sum);
        for (int k = 0; k < 3; k++)
            CHECK(r->w[k] > -1e-12 && r->w[k] < 1 + 1e-12, "vertex %zu weight %d = %g", i, k,
                  r->w[k]);
    }
}

static void check_pieces(const struct clip_split *s, unsigned nunits, const float dir[3][NDIR],
                         struct rng *r, const char *what)
{
    double total = 0;
    for (size_t p = 0; p < s->npiece; p++) {
        const struct clip_piece *pc = &s->piece[p];
        CHECK(pc->count >= 3, "%s: piece %zu has %u vertices", what, p, pc->count);
        double a = piece_area(s, pc);
        CHECK(a > -1e-12, "%s: piece %zu is wound the other way (area %g)", what, p, a);
        total += a;
        for (unsigned u = 0; u < nunits; u++) {
            CHECK(pc->face[u] >= 0 && pc->face[u] < 6, "%s: face %d", what, pc->face[u]);
            double sc = dir_scale(dir, u);
            for (unsigned k = 0; k < pc->count; k++) {
                double d[3];
                dir_at(dir, u, s->v[s->poly[pc->first + k]].w, d);
                double v = region_violation(pc->face[u], d, sc);
                CHECK(v < 1e-9, "%s: piece %zu vertex %u (unit %u) lies %g outside face %d",
                      what, p, k, u, v, pc->face[u]);
            }
        }
    }
    CHECK(fabs(total - 0.5) < 1e-9, "%s: pieces cover area %.17g of 0.5", what, total);
    for (int t = 0; t < 48; t++) {
        double a = rng_unit(r), b = rng_unit(r);
        if (a + b > 1)
            a = 1 - a, b = 1 - b;
        double pt[2] = { a, b }, w[3] = { 1 - a - b, a, b };
        int strict = 0, covered = 0;
        for (size_t p = 0; p < s->npiece; p++) {
            double in = piece_inside(s, &s->piece[p], pt);
            covered += in > -1e-9;
            if (in > 1e-9) {
                strict++;
                for (unsigned u = 0; u < nunits; u++) {
                    double d[3];
                    dir_at(dir, u, w, d);
                    double v = region_violation(s->piece[p].face[u], d, dir_scale(dir, u));
                    CHECK(v < 1e-9, "%s: point (%g, %g) of piece %zu lies %g outside face %d",
                          what, a, b, p, v, s->piece[p].face[u]);
                }
            }
        }
        CHECK(covered >= 1, "%s: point (%g, %g) lies in no piece", what, a, b);
        if (!covered && getenv("CLIP_SPLIT_DUMP"))
            for (size_t p = 0; p < s->npiece; p++)
                fprintf(stderr, "  piece %zu: inside %g area %g\n", p,
                        piece_inside(s, &s->piece[p], pt), piece_area(s, &s->piece[p]));
        CHECK(strict <= 1, "%s: point (%g, %g) lies strictly inside %d pieces", what, a, b, strict);
    }
}

/* With CLIP_SPLIT_DUMP set, a failing triangle is printed for debugging. */
static void dump(const struct clip_split *s, unsigned nunits, const float dir[3][NDIR])
{
    for (int k = 0; k < 3; k++) {
        fprintf(stderr, "  dir%d:", k);
        for (unsigned i = 0; i < 3 * nunits; i++)
            fprintf(stderr, " %a", dir[k][i]);
        fputc('\n', stderr);
    }
    for (size_t i = 0; i < s->nv; i++)
        fprintf(stderr, "  v%zu kind %d (%d,%d) u %.17g w %.17g %.17g %.17g\n", i, s->v[i].kind,
                s->v[i].a, s->v[i].b, s->v[i].u, s->v[i].w[0], s->v[i].w[1], s->v[i].w[2]);
    for (size_t p = 0; p < s->npiece; p++) {
        fprintf(stderr, "  piece %zu faces", p);
        for (unsigned u = 0; u < nunits; u++)
            fprintf(stderr, " %d", s->piece[p].face[u]);
        fprintf(stderr, ":");
        for (unsigned k = 0; k < s->piece[p].count; k++)
            fprintf(stderr, " %u(e%d)", s->poly[s->piece[p].first + k], s->edge[s->piece[p].first + k]);
        fputc('\n', stderr);
    }
}

/* ---- shared edges ---- */

struct vset {
    float p[64][4];
    int n;
};

static int cmp_vtx(const void *a, const void *b)
{
    return memcmp(a, b, 4 * sizeof(float));
}

/* The vertices pieces of triangle t = (verts) put on its edge between local vertices i, j. */
static void edge_points(const struct clip_split *s, int i, int j, const float *const pos[3],
                        struct vset *out)
{
    out->n = 0;
    for (size_t p = 0; p < s->npiece; p++)
        for (unsigned k = 0; k < s->piece[p].count; k++) {
            const struct clip_recipe *r = &s->v[s->poly[s->piece[p].first + k]];
            bool on = (r->kind == CLIP_V_ORIG && (r->a == i || r->a == j)) ||
                      (r->kind == CLIP_V_EDGE && ((r->a == i && r->b == j) || (r->a == j && r->b == i)));
            if (!on || out->n == 64)
                continue;
            clip_recipe_apply(r, pos, 4, out->p[out->n]);
            bool dup = false;
            for (int q = 0; q < out->n && !dup; q++)
                dup = memcmp(out->p[q], out->p[out->n], sizeof out->p[0]) == 0;
            if (!dup)
                out->n++;
        }
    qsort(out->p, (size_t)out->n, sizeof out->p[0], cmp_vtx);
}

static void random_pos(struct rng *r, float p[4])
{
    for (int i = 0; i < 3; i++)
        p[i] = rng_sym(r) * 10;
    p[3] = 1;
}

static void check_shared_edge(struct clip_split *s1, struct clip_split *s2, unsigned nunits,
                              struct rng *r)
{
    float dirA[3][NDIR], dirB[3][NDIR];
    bool regular = regular_family(gen_triangle(r, nunits, dirA));
    regular &= regular_family(gen_triangle(r, nunits, dirB));
    /* T1 = (A, B, C), T2 = (B, A, D), as neighbours in a mesh are wound. */
    float pos[4][4];
    for (int k = 0; k < 4; k++)
        random_pos(r, pos[k]);
    const float *d1[3] = { dirA[0], dirA[1], dirA[2] };
    const float *d2[3] = { dirA[1], dirA[0], dirB[2] };
    const float *p1[3] = { pos[0], pos[1], pos[2] }, *p2[3] = { pos[1], pos[0], pos[3] };
    if (!clip_split_triangle(s1, nunits, d1) || !clip_split_triangle(s2, nunits, d2)) {
        CHECK(0, "out of memory");
        return;
    }
    struct vset e1, e2;
    edge_points(s1, 0, 1, p1, &e1);
    edge_points(s2, 0, 1, p2, &e2);
    bool same = e1.n == e2.n && memcmp(e1.p, e2.p, (size_t)e1.n * sizeof e1.p[0]) == 0;
    bool fell_back = s1->fallbacks || s2->fallbacks;
    regular_fallbacks += regular && fell_back;
    singular_mismatches += !same;
    /* Bit-identical, except where a triangle's cells could not be merged (see clip_split.h),
     * which regular geometry never causes. */
    CHECK(same || fell_back, "shared edge: %d vertices on one side, %d on the other, or they differ",
          e1.n, e2.n);
    CHECK(!(regular && fell_back), "regular geometry fell back to cell-wise pieces");
    if (!same && getenv("CLIP_SPLIT_DUMP")) {
        fprintf(stderr, " T1:\n");
        float t1[3][NDIR], t2[3][NDIR];
        memcpy(t1, dirA, sizeof t1);
        memcpy(t2[0], dirA[1], sizeof t2[0]);
        memcpy(t2[1], dirA[0], sizeof t2[1]);
        memcpy(t2[2], dirB[2], sizeof t2[2]);
        dump(s1, nunits, (const float (*)[NDIR])t1);
        fprintf(stderr, " T2:\n");
        dump(s2, nunits, (const float (*)[NDIR])t2);
    }
}

/* A neighbour whose vertices are strictly inside one face needs no split, so a straddling
 * triangle must put nothing on the edge they share. */
static void check_unsplit_neighbour(struct clip_split *s, struct rng *r)
{
    float dir[3][NDIR], d3[NDIR];
    for (;;) {
        int face = rng_below(r, 6), a = face / 2, sg = face & 1 ? -1 : 1;
        for (int k = 0; k < 3; k++) {
            float *d = k < 2 ? dir[k] : d3;
            for (int i = 0; i < 3; i++)
                d[i] = rng_sym(r) * 0.999f;
            d[a] = sg * (1.0f + (float)rng_unit(r));
        }
        for (int i = 0; i < 3; i++)
            dir[2][i] = rng_sym(r) * 4;        /* anywhere: usually another face */
        struct clip_vclass c[3];
        for (int k = 0; k < 3; k++)
            clip_classify(1, k < 2 ? dir[k] : d3, &c[k]);
        if (clip_strict_face(&c[0], 0) == face && clip_strict_face(&c[1], 0) == face &&
            clip_strict_face(&c[2], 0) == face)
            break;
    }
    float pos[3][4];
    for (int k = 0; k < 3; k++)
        random_pos(r, pos[k]);
    const float *d[3] = { dir[0], dir[1], dir[2] }, *p[3] = { pos[0], pos[1], pos[2] };
    CHECK(clip_split_triangle(s, 1, d) > 0, "out of memory");
    struct vset e;
    edge_points(s, 0, 1, p, &e);
    CHECK(e.n == 2, "edge inside one face carries %d vertices, expected its 2 endpoints", e.n);
}

/* ---- segments ---- */

static void check_segment(unsigned nunits, struct rng *r)
{
    float dir[3][NDIR];
    gen_triangle(r, nunits, dir);
    double u[CLIP_MAX_PLANES];
    signed char faces[CLIP_MAX_PLANES + 1][CLIP_MAX_UNITS];
    size_t m = clip_split_segment(nunits, dir[0], dir[1], u, faces);
    for (size_t k = 0; k < m; k++) {
        CHECK(u[k] >= 0 && u[k] <= 1, "segment breakpoint %g", u[k]);
        if (k)
            CHECK(u[k] > u[k - 1], "segment breakpoints out of order");
        CHECK(memcmp(faces[k], faces[k + 1], nunits) != 0, "segment breakpoint %zu changes nothing", k);
    }
    for (int t = 0; t < 16; t++) {
        double x = rng_unit(r);
        size_t k = 0;
        while (k < m && u[k] <= x)
            k++;
        if ((k > 0 && x - u[k - 1] < 1e-9) || (k < m && u[k] - x < 1e-9))
            continue;
        for (unsigned un = 0; un < nunits; un++) {
            double w[3] = { 1 - x, x, 0 }, d[3];
            dir_at(dir, un, w, d);
            double v = region_violation(faces[k][un], d, dir_scale(dir, un));
            CHECK(v < 1e-9, "segment point %g lies %g outside face %d", x, v, faces[k][un]);
        }
    }
}

/* A vertex's classes: a side of each of the six planes d[a] +- d[b] exactly where that value is
 * not zero, and the strict face exactly when core's four half-spaces of that face all hold
 * strictly (ties, signed zeros, one-ulp perturbations and extreme magnitudes included). */
static void check_classify(struct rng *r)
{
    for (int it = 0; it < 200000; it++) {
        unsigned nunits = 1 + (unsigned)rng_below(r, 3);
        float d[NDIR];
        int family = rng_below(r, 4);
        for (unsigned k = 0; k < 3 * nunits; k++)
            d[k] = gen_component(r, family);
        struct clip_vclass c;
        clip_classify(nunits, d, &c);
        for (unsigned u = 0; u < nunits; u++) {
            const float *x = d + 3 * u;
            int nonzero = 0;
            for (int a = 0; a < 3; a++)
                for (int b = a + 1; b < 3; b++)
                    for (int sb = -1; sb <= 1; sb += 2)
                        nonzero += (double)x[a] + sb * (double)x[b] != 0;
            unsigned bits = (unsigned)((c.pos | c.neg) >> (CLIP_UNIT_PLANES * u)) & 63u;
            unsigned both = (unsigned)((c.pos & c.neg) >> (CLIP_UNIT_PLANES * u)) & 63u;
            CHECK(__builtin_popcount(bits) == nonzero && both == 0,
                  "classes of (%a, %a, %a): %d sides for %d nonzero planes", x[0], x[1], x[2],
                  __builtin_popcount(bits), nonzero);
            int strict = -1;
            for (int f = 0; f < CS_FACE_COUNT && strict < 0; f++) {
                struct cs_halfspace hs[4];
                cs_cube_face_halfspaces(f, hs);
                const double dd[3] = { x[0], x[1], x[2] };
                bool in = true;
                for (int k = 0; k < 4; k++)
                    in &= cs_halfspace_eval_d(&hs[k], dd) > 0;
                if (in)
                    strict = f;
            }
            CHECK(clip_strict_face(&c, u) == strict, "strict face of (%a, %a, %a): %d, expected %d",
                  x[0], x[1], x[2], clip_strict_face(&c, u), strict);
        }
    }
}

/* The one-plane path (clip_split.c: split_one_plane) gives what the arrangement gives, recipe
 * for recipe and piece for piece, bit for bit: the pixels depend on every one of them. */
static long one_plane_crossed;

static bool same_recipe(const struct clip_recipe *a, const struct clip_recipe *b)
{
    return a->kind == b->kind && a->a == b->a && a->b == b->b && a->cut == b->cut &&
           !memcmp(&a->u, &b->u, sizeof a->u) && !memcmp(a->w, b->w, sizeof a->w);
}

static void check_same_as_arrangement(const struct clip_split *s1, struct clip_split *s2,
                                      unsigned nunits, const float *const d[3], const char *what)
{
    clip_split_arrangement_only = true;
    size_t n = clip_split_triangle(s2, nunits, d);
    clip_split_arrangement_only = false;
    CHECK(n > 0, "out of memory");
    bool same = s1->nv == s2->nv && s1->npiece == s2->npiece && s1->fallbacks == s2->fallbacks;
    for (size_t i = 0; same && i < s1->nv; i++)
        same = same_recipe(&s1->v[i], &s2->v[i]);
    for (size_t p = 0; same && p < s1->npiece; p++) {
        const struct clip_piece *a = &s1->piece[p], *b = &s2->piece[p];
        same = a->first == b->first && a->count == b->count && !memcmp(a->face, b->face, nunits) &&
               !memcmp(s1->poly + a->first, s2->poly + b->first, a->count * sizeof *s1->poly) &&
               !memcmp(s1->edge + a->first, s2->edge + b->first, a->count);
    }
    struct clip_vclass c[3];
    for (int k = 0; k < 3; k++)
        clip_classify(nunits, d[k], &c[k]);
    uint64_t crossed = (c[0].pos | c[1].pos | c[2].pos) & (c[0].neg | c[1].neg | c[2].neg);
    one_plane_crossed += __builtin_popcountll(crossed) == 1;
    CHECK(same, "%s: the split differs from the arrangement's (%zu/%zu vertices, %zu/%zu pieces)",
          what, s1->nv, s2->nv, s1->npiece, s2->npiece);
}

/* Triangles that one plane alone crosses (the one-plane path's), drawn from every family. */
static void check_one_plane_triangles(struct rng *r, struct clip_split *s1, struct clip_split *s2,
                                      long count)
{
    for (long i = 0; i < count;) {
        unsigned nunits = 1 + (i % 5 == 2);
        float dir[3][NDIR];
        gen_triangle(r, nunits, dir);
        const float *d[3] = { dir[0], dir[1], dir[2] };
        struct clip_vclass c[3];
        for (int k = 0; k < 3; k++)
            clip_classify(nunits, d[k], &c[k]);
        uint64_t crossed = (c[0].pos | c[1].pos | c[2].pos) & (c[0].neg | c[1].neg | c[2].neg);
        if (__builtin_popcountll(crossed) != 1)
            continue;
        CHECK(clip_split_triangle(s1, nunits, d) > 0, "out of memory");
        char what[64];
        snprintf(what, sizeof what, "one-plane triangle %ld (%u units)", i, nunits);
        check_recipes(s1);
        check_pieces(s1, nunits, dir, r, what);
        check_same_as_arrangement(s1, s2, nunits, d, what);
        i++;
    }
}

int main(int argc, char **argv)
{
    long count = argc > 1 ? atol(argv[1]) : 20000;
    struct rng r = { 0x5eed0c11bull };
    struct clip_split s1 = { 0 }, s2 = { 0 };
    struct rng rc = { 0xc1a551f1ull };
    check_classify(&rc);
    long split = 0, pieces = 0;
    for (long i = 0; i < count; i++) {
        unsigned nunits = 1 + (i % 7 == 3) + (i % 13 == 5);
        float dir[3][NDIR];
        gen_triangle(&r, nunits, dir);
        const float *d[3] = { dir[0], dir[1], dir[2] };
        size_t n = clip_split_triangle(&s1, nunits, d);
        CHECK(n > 0, "out of memory");
        split += n > 1;
        pieces += (long)n;
        check_recipes(&s1);
        char what[64];
        snprintf(what, sizeof what, "triangle %ld (%u units)", i, nunits);
        int before = check_failures;
        check_pieces(&s1, nunits, dir, &r, what);
        check_same_as_arrangement(&s1, &s2, nunits, d, what);
        if (check_failures > before) {
            fprintf(stderr, "%s failed\n", what);
            if (getenv("CLIP_SPLIT_DUMP"))
                dump(&s1, nunits, dir);
        }
        if (i % 4 == 0)
            check_shared_edge(&s1, &s2, nunits, &r);
        if (i % 16 == 0)
            check_unsplit_neighbour(&s1, &r);
        check_segment(nunits, &r);
    }
    check_one_plane_triangles(&r, &s1, &s2, count / 2);
    printf("%ld triangles compared with the arrangement, %ld of them crossed by one plane\n",
           count + count / 2, one_plane_crossed);
    printf("%ld triangles, %ld split, %ld pieces; adversarial shared edges that differ after a"
           " cell-wise fallback: %ld of %ld\n", count, split, pieces, singular_mismatches,
           (count + 3) / 4);
    clip_split_free(&s1);
    clip_split_free(&s2);
    return check_done("test_clip_split");
}
