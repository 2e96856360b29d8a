/* SPDX-License-Identifier: MIT */
/** \file dt.h — the differential tester's pieces: sequences of GL operations as text lines,
 * their generator, their executor, and the transcript both write.
 *
 * A sequence is a list of lines `Name arg arg ...` (ops).  The generator writes them from a
 * seed; the executor parses and runs them on the current GL context and prints, per op, every
 * glGetError and every query result.  The same text runs on the raw host and through cubeshim,
 * and the two transcripts are compared (tests/difftest/difftest.py).  Sequences replayed from
 * files (regressions, shrunk reproducers) go through exactly the same parser.
 */
#ifndef DT_H
#define DT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define DT_WIDTH 32                 /* framebuffer of every sequence */
#define DT_HEIGHT 32
#define DT_MAX_ARGS 160         /* a Prim op carries its vertices */
#define DT_LINE 2048

/* ---- PRNG (splitmix64: one 64-bit state per sequence, so a seed names a sequence) ---- */
struct dt_rng { uint64_t s; };
uint64_t dt_next(struct dt_rng *r);
int dt_below(struct dt_rng *r, int n);                  /* uniform in [0, n) */
double dt_unit(struct dt_rng *r);                       /* uniform in [0, 1) */
double dt_range(struct dt_rng *r, double lo, double hi);
int dt_chance(struct dt_rng *r, int percent);

/* ---- enums by name (values from the system's GL headers) ---- */
const char *dt_enum_name(unsigned v);                   /* NULL when not in the table */
int dt_enum_value(const char *name, unsigned *v);       /* 1 when found */

/* ---- a parsed op ---- */
struct dt_op {
    char name[40];
    int n;                      /* arguments */
    long i[DT_MAX_ARGS];        /* each argument as an integer (enums, counts) */
    double f[DT_MAX_ARGS];      /* and as a number */
    char s[8][40];              /* the first tokens as text (FORM and KIND words) */
};
int dt_parse(const char *line, struct dt_op *op, char *err, size_t n);

/* ---- generation: append a sequence's op lines to out (one per line) ---- */
struct dt_buf { char *p; size_t len, cap; };
void dt_buf_printf(struct dt_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void dt_buf_free(struct dt_buf *b);
void dt_generate(uint64_t seed, struct dt_buf *out);
/* --generator N: which generator makes a seed's sequence.  1 made every sequence until
 * 2026-12-15, the 10^5 runs' seeds included: its quads, quad strips and polygons have
 * vertices uniform in [-1,1]^3, mostly neither planar nor convex.  2, the default, makes the
 * same sequence with each such quad and polygon planar and convex (dt_shape.c): the same
 * lines, only their positions differ (Prim) or `convex` is added (Arrays GL_QUADS). */
extern int dt_gen_version;
#define DT_GEN_VERSION_MAX 2
/* dt_shape.c: N vertices (x, y, z, w) of a planar polygon (or quad strip) whose window
 * projection is strictly convex (each quad of the strip); FLAT: in z = 0 (glVertex2f); HOMOG:
 * w in {0.75, 1, 1.25, 1.5}; Q > 0: every printed coordinate a multiple of 0.001, exactly. */
void dt_convex_polygon(struct dt_rng *r, int n, int flat, int homog, double q, double p[][4]);
void dt_convex_strip(struct dt_rng *r, int n, int flat, int homog, double q, double p[][4]);
/* --exact-filtering: cube maps are only sampled in ways whose result the spec fixes and Mesa
 * honours (wrap CLAMP_TO_EDGE, MIN_FILTER = MAG_FILTER, NEAREST or LINEAR), see dt_gen.c. */
extern int dt_gen_exact_filtering;

/* ---- execution ---- */
struct dt_exec_opts {
    int mask;                   /* seam-mask rendering: faces uniform, colours white, see README */
    int notes;                  /* print spec notes (incomplete cube beside another target) */
    int bgra_as_rgba;           /* cube faces' GL_BGRA uploads sent as GL_RGBA (the D13 rule) */
    int no_seamless;            /* Enable(TEXTURE_CUBE_MAP_SEAMLESS) sent as Disable (the seamless
                                   band of the image rule) */
    int flush_ends;             /* a glFlush after every glEnd and glRect (the D17 rule) */
    int reselect_unit;          /* before every draw outside lists, glActiveTexture(GL_TEXTURE0)
                                   and back to the active unit (the D18 rule) */
    int incomplete_notes;       /* `N k INC unit=u` before a draw with an enabled cube map that is
                                   not cube complete (the D21 rule) */
    const char *tex_jitter;     /* each draw's texture matrices rotated by 1e-5 radian about this
                                   axis, x+ x- y+ y- z+ z- (the D22 rule) */
    int whole_prims;            /* GL_LINES, GL_TRIANGLES, GL_QUADS draws without the vertices
                                   of an incomplete last primitive (the D25 rule) */
    int hulls;                  /* `N k HULL x y ...` after a draw of a quad or polygon that is
                                   not convex in the window (the D26 rule) */
};
/* Runs one op, appends its results (queries) to res; errors are collected by the caller. */
int dt_exec(const struct dt_op *op, const struct dt_exec_opts *o, struct dt_buf *res);
void dt_exec_reset(const struct dt_exec_opts *o);       /* per-sequence executor state */
int dt_is_draw(const char *name);
extern int dt_exec_compiling;              /* set by the caller: a list is being compiled */
void dt_note_draw(const struct dt_exec_opts *o, int opno, FILE *out);
void dt_note_reset(void);                /* D7 notes (dt_judge.c): per sequence */
void dt_note_before(const struct dt_exec_opts *o, const struct dt_op *op, int compiling, int opno,
                    FILE *out);
void dt_note_after(const struct dt_exec_opts *o, const struct dt_op *op, int compiling, int failed);
int dt_cube_complete(void);
void dt_note_hulls(const struct dt_op *op, const struct dt_exec_opts *o, int opno, FILE *out);
                                         /* D26 notes (dt_draw.c) */
void dt_note_incomplete(int opno, FILE *out);   /* D21 notes (dt_judge.c) */             /* the active unit's bound cube map, per the spec */

/* ---- --check-profile: where a sequence samples a cube outside the exact-filtering profile ---- */
void dt_profile_check(const struct dt_exec_opts *o, char *text, FILE *out);

/* ---- the seam mask's texel values (README: "image rule") ---- */
unsigned char dt_mask_value(unsigned target);

/* ---- transcript helpers ---- */
void dt_print_image(FILE *out, const unsigned char *rgba, int w, int h);
int dt_png_load(void);                                  /* dt_png.c: 0 (and a message) if not */
int dt_write_png(const char *path, const unsigned char *rgba, int w, int h);
uint64_t dt_hash(const void *p, size_t n);

#endif
