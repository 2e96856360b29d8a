/* SPDX-License-Identifier: MIT */
/** \file test_clip_build.c — the builder keeps what needs no split as the program drew it, and splits the rest as the host decomposes it, winding, edge flags and flat colours kept.
 *
 * EXT_texture_cube_map, 3.8.10: a primitive whose directions stay in one face samples only
 * that face, so it goes to the host unchanged (same mode, same vertices, new coordinates
 * (s', t', 0, q') with s'/q' = s).  Every other primitive becomes triangles in the host's own
 * decomposition (clip_build.h), split per face; GL 1.3, 2.6.2: "Each vertex of a polygon,
 * separate triangle, or separate quadrilateral ... is flagged as the start of either a
 * boundary or non-boundary edge": the split adds no boundary; 2.13.7 (flat shading): every
 * piece shows the colour of the primitive's provoking vertex.
 */
#include "clip_build.h"
#include "cs_core.h"

#include "check.h"

#include <math.h>
#include <stdlib.h>

#define N 64

static struct cs_emu_vertex v[N];
static float dir[N][3];
static struct clip_vclass cls[N];
static uint32_t strict[N];

/* Vertex i at position (x, y) with direction d and a colour of its own. */
static void vertex(int i, float x, float y, float dx, float dy, float dz)
{
    memset(&v[i], 0, sizeof v[i]);
    v[i].pos[0] = x, v[i].pos[1] = y, v[i].pos[3] = 1;
    v[i].color[0] = (float)i / N, v[i].color[1] = 1 - (float)i / N, v[i].color[3] = 1;
    v[i].edge = 1;
    dir[i][0] = dx, dir[i][1] = dy, dir[i][2] = dz;
    clip_sanitize(1, dir[i]);
    clip_classify(1, dir[i], &cls[i]);
    int f = clip_strict_face(&cls[i], 0);
    strict[i] = f < 0 ? 0 : (uint32_t)(f + 1);
}

static struct clip_draw draw_of(GLenum mode, int n)
{
    return (struct clip_draw){ .mode = mode, .v = v, .n = (size_t)n, .dir = &dir[0][0],
                               .cls = cls, .strict = strict, .units_used = 1 };
}

static double area2(const struct cs_emu_vertex *a, const struct cs_emu_vertex *b,
                    const struct cs_emu_vertex *c)
{
    return (b->pos[0] - a->pos[0]) * (c->pos[1] - a->pos[1]) -
           (b->pos[1] - a->pos[1]) * (c->pos[0] - a->pos[0]);
}

/* Every vertex of a run samples its run's face inside [0, 1]^2. */
static void check_coords(const struct clip_run *r, const char *what)
{
    for (size_t i = 0; i < r->n; i++) {
        const GLfloat *t = r->v[i].tex[0];
        CHECK(t[3] > 0, "%s: q' = %g", what, t[3]);
        double s = t[0] / t[3], tt = t[1] / t[3];
        CHECK(s > -1e-5 && s < 1 + 1e-5 && tt > -1e-5 && tt < 1 + 1e-5,
              "%s: vertex %zu samples (%g, %g) of face %d", what, i, s, tt, r->face[0]);
    }
}

static void test_uniform_quads(struct clip_build *b)
{
    for (int q = 0; q < 4; q++)
        for (int k = 0; k < 4; k++)
            vertex(4 * q + k, (float)(q + (k == 1 || k == 2)), (float)(k >= 2), 1,
                   0.2f * (float)k - 0.3f, 0.1f * (float)q);
    struct clip_draw d = draw_of(GL_QUADS, 16);
    CHECK(clip_build_run(b, &d), "out of memory");
    CHECK(b->nrun == 1 && b->run[0].mode == GL_QUADS && b->run[0].kind == CLIP_HOST &&
              b->run[0].n == 16 && b->run[0].face[0] == CS_FACE_POS_X,
          "quads inside +X: %zu runs, mode 0x%x, %zu vertices", b->nrun,
          b->nrun ? b->run[0].mode : 0, b->nrun ? b->run[0].n : 0);
    for (int i = 0; i < 16 && b->nrun; i++)
        CHECK(memcmp(b->run[0].v[i].pos, v[i].pos, sizeof v[i].pos) == 0 &&
                  memcmp(b->run[0].v[i].color, v[i].color, sizeof v[i].color) == 0,
              "quad vertex %d changed", i);
    if (b->nrun)
        check_coords(&b->run[0], "uniform quads");
}

/* The triangles of a run in the host's order: GL_TRIANGLES, or the strips of a
 * GL_TRIANGLE_STRIP run, triangle j of a strip being (j, j+1, j+2), odd j (j+1, j, j+2)
 * (GL 1.3, 2.6.1).  Returns the count; tri[k] gets the vertex indices into the run. */
static size_t run_triangles(const struct clip_run *r, size_t (*tri)[3], size_t cap)
{
    size_t n = 0;
    if (r->mode == GL_TRIANGLES)
        for (size_t i = 0; i + 2 < r->n && n < cap; i += 3, n++)
            tri[n][0] = i, tri[n][1] = i + 1, tri[n][2] = i + 2;
    if (r->mode == GL_TRIANGLE_STRIP)
        for (size_t k = 0; k < r->nstrip; k++)
            for (size_t j = 0; j + 2 < (size_t)r->count[k] && n < cap; j++, n++) {
                size_t f = (size_t)r->first[k] + j;
                tri[n][0] = j & 1 ? f + 1 : f, tri[n][1] = j & 1 ? f : f + 1, tri[n][2] = f + 2;
            }
    return n;
}

/* A strip across +X/+Y/+Z: every output triangle keeps the strip's winding; what is not split
 * stays strips (GL_TRIANGLE_STRIP) or becomes triangles, nothing else. */
static void test_strip_winding(struct clip_build *b)
{
    for (int i = 0; i < 12; i++) {
        float t = (float)(i / 2) / 5;
        vertex(i, (float)(i / 2), (float)(i & 1), 1 - t, t, 0.3f + 0.5f * (float)(i & 1));
    }
    struct clip_draw d = draw_of(GL_TRIANGLE_STRIP, 12);
    CHECK(clip_build_run(b, &d), "out of memory");
    double want = area2(&v[0], &v[1], &v[2]) > 0 ? 1 : -1;
    size_t tris = 0;
    for (size_t r = 0; r < b->nrun; r++) {
        CHECK(b->run[r].mode == GL_TRIANGLES || b->run[r].mode == GL_TRIANGLE_STRIP,
              "a partly split strip gives strips and triangles, got mode 0x%x", b->run[r].mode);
        check_coords(&b->run[r], "strip");
        size_t t[64][3], nt = run_triangles(&b->run[r], t, 64);
        for (size_t i = 0; i < nt; i++) {
            const struct cs_emu_vertex *rv = b->run[r].v;
            double a = area2(&rv[t[i][0]], &rv[t[i][1]], &rv[t[i][2]]);
            CHECK(a * want >= -1e-9, "run %zu triangle %zu is wound the other way", r, i);
        }
        tris += nt;
    }
    CHECK(tris > 10, "the strip's 10 triangles, some split: got %zu", tris);
}

/* A strip whose two triangles at each end reach into +Z and whose ten in between lie in +X:
 * those ten stay one strip, the program's vertices 2..13 unchanged (an even start: the same
 * triangles, the same winding), the four others are split. */
static void test_substrip(struct clip_build *b)
{
    for (int i = 0; i < 16; i++)
        vertex(i, (float)(i / 2), (float)(i & 1), 1, 0.2f * (float)(i & 1) - 0.1f,
               i < 2 || i >= 14 ? 1.5f : 0.2f);
    struct clip_draw d = draw_of(GL_TRIANGLE_STRIP, 16);
    CHECK(clip_build_run(b, &d), "out of memory");
    size_t strips = 0, split = 0;
    for (size_t r = 0; r < b->nrun; r++) {
        const struct clip_run *run = &b->run[r];
        split += run->kind == CLIP_CPU;
        if (run->mode != GL_TRIANGLE_STRIP)
            continue;
        CHECK(run->face[0] == CS_FACE_POS_X && run->kind == CLIP_HOST,
              "the sub-strip samples +X from the program's vertices: face %d", run->face[0]);
        for (size_t k = 0; k < run->nstrip; k++, strips++) {
            CHECK(run->count[k] == 12, "sub-strip of %d vertices, expected 12", run->count[k]);
            for (int i = 0; i < run->count[k] && run->count[k] == 12; i++)
                CHECK(memcmp(run->v[run->first[k] + i].pos, v[2 + i].pos, sizeof v[0].pos) == 0 &&
                          memcmp(run->v[run->first[k] + i].color, v[2 + i].color,
                                 sizeof v[0].color) == 0,
                      "sub-strip vertex %d is not the program's vertex %d", i, 2 + i);
        }
        check_coords(run, "sub-strip");
    }
    CHECK(strips == 1, "one sub-strip, got %zu", strips);
    CHECK(split > 0, "the end triangles cross into +Z and are split");
}

/* A polygon across faces, some edges flagged off: the flagged length drawn in LINE mode is
 * the polygon's, nothing inside is flagged. */
static void test_edge_flags(struct clip_build *b)
{
    const int n = 7;
    double flagged = 0;
    for (int i = 0; i < n; i++) {
        double a = 2 * M_PI * i / n;
        vertex(i, (float)cos(a), (float)sin(a), (float)cos(a), (float)sin(a), 0.4f);
        v[i].edge = i % 3 != 1;
    }
    for (int i = 0; i < n; i++)
        if (v[i].edge != 0)
            flagged += hypot(v[(i + 1) % n].pos[0] - v[i].pos[0], v[(i + 1) % n].pos[1] - v[i].pos[1]);
    b->edge_flags = true;
    struct clip_draw d = draw_of(GL_POLYGON, n);
    CHECK(clip_build_run(b, &d), "out of memory");
    double got = 0;
    for (size_t r = 0; r < b->nrun; r++)
        for (size_t i = 0; i + 2 < b->run[r].n; i += 3)
            for (int k = 0; k < 3; k++) {
                const struct cs_emu_vertex *p = &b->run[r].v[i + k], *q = &b->run[r].v[i + (k + 1) % 3];
                if (p->edge != 0)
                    got += hypot(q->pos[0] - p->pos[0], q->pos[1] - p->pos[1]);
            }
    b->edge_flags = false;
    CHECK(fabs(got - flagged) < 1e-4, "flagged edge length %g, the polygon's is %g", got, flagged);
}

/* Flat shading: every piece of a split polygon has the polygon's first vertex's colour (GL
 * 1.3, table 2.8: "independent polygon: 1"). */
static void test_flat_colour(struct clip_build *b)
{
    for (int i = 0; i < 6; i++) {
        double a = 2 * M_PI * i / 6;
        vertex(i, (float)cos(a), (float)sin(a), (float)cos(a), (float)sin(a), -0.2f);
    }
    b->flat = true;
    struct clip_draw d = draw_of(GL_POLYGON, 6);
    CHECK(clip_build_run(b, &d), "out of memory");
    bool split = false;
    for (size_t r = 0; r < b->nrun; r++) {
        split |= b->run[r].kind == CLIP_CPU;
        for (size_t i = 0; b->run[r].kind == CLIP_CPU && i < b->run[r].n; i++)
            CHECK(memcmp(b->run[r].v[i].color, v[0].color, sizeof v[0].color) == 0,
                  "piece vertex %zu of run %zu has another colour than vertex 1's", i, r);
    }
    b->flat = false;
    CHECK(split, "a polygon around the z axis spans four faces");
}

/* Points: each samples its own direction's face (core's selection). */
static void test_points(struct clip_build *b)
{
    static const float d[6][3] = { { 1, 0.5f, 0 }, { -1, 0, 0.9f }, { 0.3f, 2, 0 },
                                   { 0, -1, 0.99f }, { 0.1f, 0.1f, 1 }, { 1, 1, 1 } };
    for (int i = 0; i < 6; i++)
        vertex(i, (float)i, 0, d[i][0], d[i][1], d[i][2]);
    struct clip_draw dr = draw_of(GL_POINTS, 6);
    CHECK(clip_build_run(b, &dr), "out of memory");
    size_t seen = 0;
    for (size_t r = 0; r < b->nrun; r++)
        for (size_t i = 0; i < b->run[r].n; i++, seen++) {
            int want = -1;
            for (int k = 0; k < 6; k++)
                if (b->run[r].v[i].pos[0] == (float)k)
                    want = cs_cube_select_f(d[k], NULL, NULL);
            CHECK(b->run[r].face[0] == want, "point at x=%g in face %d, core selects %d",
                  b->run[r].v[i].pos[0], b->run[r].face[0], want);
        }
    CHECK(seen == 6, "6 points drawn, got %zu", seen);
}

/* The tie bias over a primitive whose component is tiny at every vertex but whose direction
 * nearly vanishes at one (clip_build.c, CLIP_TIE_TINY): a sphere's equator under NORMAL_MAP on
 * T with S and R the current -1.5e-32 and 6.1e-17 (seed 15008).  llvmpipe's float
 * s = sc * (0.5/|ma|) + 0.5 is 1/2 there but in a sliver at the equator, and NEAREST takes the
 * upper texel; so every +-Y vertex not at the sliver must carry the bias in both s' and t'
 * (on -Y, tc = -r: the exact t is a hair below 1/2).  And a pole's (x, z of 1e-17 at one
 * vertex only, 0.3 elsewhere) must not: its s there stays 1/2. */
static void test_tiny_ties(struct clip_build *b)
{
    const float x = -1.5e-32f, r = 6.1e-17f, y = 0.38268343f;
    double bias = clip_tie_bias(GL_NEAREST, GL_NEAREST, 8);
    b->tie_bias[0] = bias;
    for (int side = 0; side < 2; side++) {
        float sy = side ? y : -y;
        vertex(0, 0, 0, x, 0, r);                       /* the equator: r is the major axis */
        vertex(1, 4, side ? 3 : -3, x, sy, r);
        vertex(2, -4, side ? 3 : -3, x, sy, r);
        struct clip_draw d = draw_of(GL_TRIANGLES, 3);
        CHECK(clip_build_run(b, &d), "out of memory");
        size_t seen = 0;
        for (size_t k = 0; k < b->nrun; k++) {
            const struct clip_run *run = &b->run[k];
            if (run->face[0] != (side ? CS_FACE_POS_Y : CS_FACE_NEG_Y))
                continue;
            for (size_t i = 0; i < run->n; i++) {
                const GLfloat *t = run->v[i].tex[0];
                if (!(t[3] > 1e-3f))                    /* the split's vertices, |ma| = r */
                    continue;
                seen++;
                CHECK(t[0] / t[3] >= 0.5 + 0.99 * bias && t[1] / t[3] >= 0.5 + 0.99 * bias,
                      "%s vertex (%g, %g): (s, t) = (%.9g, %.9g), not biased by %g above 1/2",
                      side ? "+Y" : "-Y", run->v[i].pos[0], run->v[i].pos[1], t[0] / t[3],
                      t[1] / t[3], bias);
            }
        }
        CHECK(seen >= 2, "%s: the two vertices off the equator drawn on it: %zu",
              side ? "+Y" : "-Y", seen);
    }
    vertex(0, 0, 0, 1e-17f, 1, 1e-17f);                 /* a pole */
    vertex(1, 4, 3, 0.3f, 0.9f, 0.1f);
    vertex(2, -4, 3, -0.2f, 0.9f, 0.3f);
    struct clip_draw d = draw_of(GL_TRIANGLES, 3);
    CHECK(clip_build_run(b, &d), "out of memory");
    size_t seen = 0;
    for (size_t k = 0; k < b->nrun; k++)
        for (size_t i = 0; i < b->run[k].n; i++) {
            const GLfloat *t = b->run[k].v[i].tex[0];
            if (b->run[k].v[i].pos[0] != 0 || b->run[k].v[i].pos[1] != 0)
                continue;
            seen++;
            CHECK(fabs(t[0] / t[3] - 0.5) < 1e-6 && fabs(t[1] / t[3] - 0.5) < 1e-6,
                  "the pole: (s, t) = (%.9g, %.9g), the exact (1/2, 1/2) without a bias",
                  t[0] / t[3], t[1] / t[3]);
        }
    CHECK(seen == 1, "the pole's vertex drawn once: %zu", seen);
    b->tie_bias[0] = 0;
}

/* The NEAREST bias towards sc's side where sc is small beside a large |ma| at every vertex
 * (clip_build.c, CLIP_TIE_NEAR): seed 79132's reflection x of up to 1e7 beside T and R of 0.47
 * and 0.83 on a 2x2 face.  Every vertex of the -X face: s and t a quarter texel up (sc = z,
 * tc = -y); with z and y of the other sign, down; with z of both signs over the triangle, s
 * unbiased (its exact value, within float of 1/2) and t still up. */
static void test_near_ties(struct clip_build *b)
{
    double bias = clip_tie_bias(GL_NEAREST, GL_NEAREST, 2);
    b->tie_bias[0] = bias;
    const float mx[3] = { -9.5e6f, -2842.0f, -5.0e5f };
    for (int c = 0; c < 3; c++) {
        float sy = c == 1 ? 0.47f : -0.47f;             /* tc = -y */
        for (int i = 0; i < 3; i++) {
            float sz = c == 0 ? 0.83f : c == 1 ? -0.83f : (i == 1 ? -0.83f : 0.83f);
            vertex(i, i == 1 ? 4 : i == 2 ? -4 : 0, i ? 3 : 0, mx[i], sy, sz);
        }
        struct clip_draw d = draw_of(GL_TRIANGLES, 3);
        CHECK(clip_build_run(b, &d), "out of memory");
        size_t seen = 0;
        for (size_t k = 0; k < b->nrun; k++) {
            const struct clip_run *run = &b->run[k];
            CHECK(run->face[0] == CS_FACE_NEG_X, "case %d: face %d, not -X", c, run->face[0]);
            for (size_t i = 0; i < run->n; i++, seen++) {
                const GLfloat *t = run->v[i].tex[0];
                double s_ = t[0] / t[3], t_ = t[1] / t[3];
                double want_s = c == 0 ? 0.5 + bias : c == 1 ? 0.5 - bias : 0.5;
                double want_t = c == 1 ? 0.5 - bias : 0.5 + bias;
                CHECK(fabs(s_ - want_s) < 0.01 * bias && fabs(t_ - want_t) < 0.01 * bias,
                      "case %d vertex %zu: (s, t) = (%.9g, %.9g), want (%.9g, %.9g)", c, i, s_,
                      t_, want_s, want_t);
            }
        }
        CHECK(seen == 3, "case %d: 3 vertices drawn, got %zu", c, seen);
    }
    b->tie_bias[0] = 0;
}

int main(void)
{
    struct clip_build b = { .nunits = 1, .unit = { 0 } };
    test_uniform_quads(&b);
    test_strip_winding(&b);
    test_substrip(&b);
    test_edge_flags(&b);
    test_flat_colour(&b);
    test_points(&b);
    test_tiny_ties(&b);
    test_near_ties(&b);
    clip_build_free(&b);
    return check_done("test_clip_build");
}
