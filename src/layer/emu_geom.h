/* SPDX-License-Identifier: MIT */
/** \file emu_geom.h — the geometry half's private interface (emu_geom*.c, emu_lists.c, emu_emit.c).
 *
 * The geometry half has one job: at every draw entry point, either let the host draw (the plan
 * says nothing needs the layer: zero extra host calls) or capture exactly the vertices the host
 * would have processed, with every current attribute, and hand them to the backend.
 *
 * Everything a draw can be made of is expressed as a small stream of struct cs_gop commands
 * (begin, attribute, vertex, evaluator coordinate, material, end).  Immediate mode applies
 * them as they come (the capture), display lists record them and replay them into the same
 * capture when a list is called and the plan at that time needs the layer.
 */
#pragma once

#include "emu.h"

#include <GL/glext.h>
#include <stdint.h>

/* ---------------------------------------------------------------------------------------- */
/* The command stream */

enum cs_gop_kind {
    GOP_VERTEX,          /* f: x y z w */
    GOP_NORMAL,          /* f: x y z */
    GOP_COLOR,           /* f: r g b a */
    GOP_SECONDARY,       /* f: r g b */
    GOP_FOG,             /* f[0] */
    GOP_EDGE,            /* f[0]: 1 or 0 */
    GOP_TEX,             /* unit; f: s t r q */
    GOP_MATERIAL,        /* a: face, b: pname, f (or i when unit = 1): up to 4 values */
    GOP_EVAL1,           /* f[0]: u */
    GOP_EVAL2,           /* f[0], f[1]: u, v (double precision kept in d) */
    GOP_EVALPOINT1,      /* i[0] */
    GOP_EVALPOINT2,      /* i[0], i[1] */
    GOP_BEGIN,           /* a: mode; unit: GOP_F_ARRAYS */
    GOP_END,
    GOP_EVALMESH1,       /* a: mode; i[0..1] */
    GOP_EVALMESH2,       /* a: mode; i[0..3] */
    GOP_GENERIC,         /* unit: generic attribute index >= 1; f: x y z w (attribute 0 is
                          * GOP_VERTEX) */
};

#define GOP_F_ARRAYS 1u  /* BEGIN of a vertex-array draw: current values are restored after it */

struct cs_gop {
    uint8_t kind;
    uint8_t unit;
    GLenum a, b;
    union {
        GLfloat f[4];
        GLint i[4];
        GLdouble d[2];
    };
};

/* ---------------------------------------------------------------------------------------- */
/* Per-context state */

enum cs_geom_begin { GB_NONE, GB_HOST, GB_CAPTURE };

enum cs_geom_plan {
    CS_PLAN_BUILD,                 /* ask cs_emu_plan_build now */
    CS_PLAN_EMULATE,               /* g->plan is built and needs the layer */
    CS_PLAN_DIRECT,                /* the plan needs nothing: emit the capture as it is */
};


/* One glMaterial inside a captured glBegin/glEnd, before vertex `at`. */
struct cs_geom_material {
    size_t at;
    GLenum face, pname;
    bool is_int;                   /* glMateriali(v): the values are GLint, passed on as such */
    union {
        GLfloat f[4];
        GLint i[4];
    };
};

struct cs_geom_map {               /* one evaluator map as read back from the host */
    int order[2];
    double dom[4];                 /* u1 u2 (v1 v2) */
    int k;                         /* values per control point */
    double *coef;
    size_t coef_cap;
};

struct cs_geom_eval {              /* the maps of one dimension, read lazily per draw */
    bool valid;
    struct cs_geom_map vertex, color, normal, tex;
    bool has_vertex, has_color, has_normal, has_tex;
    bool auto_normal;
    int grid_n[2];
    double grid[4];                /* u1 u2 (v1 v2) */
};

struct cs_geom_rec;                /* the display list being compiled (emu_lists.c) */
struct cs_geom_arrays;             /* vertex-array state read back for ArrayElement */

#define CS_GEOM_SLOTS 256

struct cs_geom {
    unsigned nunits;               /* texture coordinate sets captured (≤ CS_EMU_UNITS) */
    int version;                   /* host GL version, major*10 + minor */

    /* glBegin/glEnd */
    enum cs_geom_begin in_begin;
    GLenum mode;
    bool emulate;                  /* the capture goes to the backend (else: plain emission) */
    bool arrays;                   /* a vertex-array draw: restore `saved` after it */
    struct cs_emu_plan plan;
    struct cs_emu_vertex cur;      /* the program's current values */
    struct cs_emu_vertex saved;
    bool cur_valid;                /* cur is the host's already: the next begin need not ask */
    enum cs_geom_plan next_plan;   /* how the next replayed BEGIN/EVALMESH learns its plan */
    unsigned next_source;          /* enum cs_emu_source of the next capture (set by its caller) */
    unsigned source;               /* that of the capture under way */
    bool eval_hold;                /* keep the evaluator maps across the captures of a mesh */
    unsigned attrs;                /* CS_ATTR_* given explicitly since glBegin */
    unsigned emitted;              /* CS_ATTR_* that cs_emu_emit sent as arrays */
    struct cs_emu_vertex *v;       /* captured vertices (reused) */
    size_t n, cap;
    struct cs_geom_material *mat;
    size_t nmat, matcap;
    struct cs_geom_eval eval[2];   /* 1D, 2D maps */
    struct cs_geom_arrays *ae;     /* arrays as read for glArrayElement, valid during a capture */
    bool ae_valid;

    /* dispatch slots swapped between host and capture */
    struct cs_dispatch *d;
    bool swapped;
    unsigned nslots;
    size_t slot_off[CS_GEOM_SLOTS];
    void *slot_hook[CS_GEOM_SLOTS];
    void *slot_saved[CS_GEOM_SLOTS];

    struct cs_geom_begin_tables *begin_tables;   /* emu_begin.c */

    /* display lists */
    struct cs_geom_rec *rec;
    struct cs_geom_share *lists;
    GLuint list_base;
    int call_depth;

    /* scratch for array reads and emission (reused) */
    unsigned char *scratch;
    size_t scratch_cap;
    GLboolean *edges;
    size_t edges_cap;
    struct cs_emu_vertex *tmp;
    size_t tmp_cap;
    GLuint *idx;
    size_t idx_cap;
    GLuint *ident;                 /* 0, 1, 2, ... for indexed emission */
    size_t ident_n;
};

/** The geometry data of an emulating context (created by cs_emu_geom_install). */
static inline struct cs_geom *cs_geom(struct cs_context *c)
{
    return *(struct cs_geom **)cs_emu_geom_data(c);
}

/* ---- emu_geom.c: the capture ---- */

/** Start a capture of `mode`.  The plan is built here (CS_PLAN_BUILD) or known; a capture
 * whose plan needs nothing is emitted as it is at the end (used where the host cannot be
 * handed the program's original calls: replaying a list while it is compiled). */
void cs_geom_begin(struct cs_context *c, struct cs_geom *g, GLenum mode, enum cs_geom_plan plan,
                   bool arrays);
void cs_geom_end(struct cs_context *c, struct cs_geom *g);
/** Apply one stream command to the capture (or, for BEGIN/END/EVALMESH, run it). */
void cs_geom_apply(struct cs_context *c, struct cs_geom *g, const struct cs_gop *op);
/** Set one current attribute of the capture (kind GOP_NORMAL ... GOP_TEX). */
void cs_geom_set(struct cs_geom *g, unsigned kind, unsigned unit, const GLfloat f[4]);
/** Append a vertex at p with the current attributes. */
void cs_geom_vertex(struct cs_geom *g, const GLfloat p[4]);
/** Reserve n more vertices of the capture buffer (NULL when out of memory). */
struct cs_emu_vertex *cs_geom_reserve(struct cs_geom *g, size_t n);
/** Add a slot to those swapped between the host and the hooks (at installation). */
void cs_geom_add_slot(struct cs_geom *g, size_t offset, void *hook);
/** Point the capture slots at the hooks (on) or back at what they were. */
void cs_geom_swap(struct cs_context *c, struct cs_geom *g, bool on);
/** A second vertex buffer of at least n vertices (reused; NULL when out of memory). */
struct cs_emu_vertex *cs_geom_tmp(struct cs_geom *g, size_t n);
/** Scratch memory of at least n bytes (reused; NULL when out of memory). */
void *cs_geom_scratch(struct cs_geom *g, size_t n);
/** Is mode one of GL_POINTS ... GL_POLYGON? */
bool cs_geom_mode_ok(GLenum mode);

/* ---- emu_geom_arrays.c: client vertex arrays and buffer objects ---- */

void cs_geom_arrays_install(struct cs_context *c, struct cs_dispatch *d);
/** glArrayElement(i) inside a capture: the current values become the arrays' and, when the
 * vertex array is enabled, a vertex is added. */
void cs_geom_array_element(struct cs_context *c, struct cs_geom *g, GLint i);
/** While compiling: the stream of commands glArrayElement(i) stands for, dereferenced now. */
void cs_geom_record_array_element(struct cs_context *c, struct cs_geom *g, GLint i);

/* ---- emu_geom_eval.c: evaluators ---- */

void cs_geom_eval_install(struct cs_context *c, struct cs_dispatch *d);
void cs_geom_eval_coord(struct cs_context *c, struct cs_geom *g, int dim, double u, double v);
void cs_geom_eval_point(struct cs_context *c, struct cs_geom *g, int dim, GLint i, GLint j);
/** glEvalMesh1/2 as the spec's sequence of glBegin/glEvalCoord/glEnd, captured. */
void cs_geom_eval_mesh(struct cs_context *c, struct cs_geom *g, int dim, GLenum mode,
                       const GLint range[4], enum cs_geom_plan plan);
void cs_geom_eval_invalidate(struct cs_geom *g);
void cs_geom_eval_free(struct cs_geom *g);

/* ---- emu_lists.c: display lists ---- */

void cs_geom_lists_install(struct cs_context *c, struct cs_dispatch *d);
/* ---- emu_begin.c: what is refused between glBegin and glEnd (installed last) ---- */
void cs_geom_begin_install(struct cs_context *c, struct cs_dispatch *d);
void cs_geom_begin_fini(struct cs_context *c, struct cs_geom *g);
/** Keep the host inside an empty glBegin of its own (on) or not: what it runs meanwhile meets
 * its own Begin/End check (a list's host segment called inside a capture). */
void cs_geom_host_begin_hold(struct cs_context *c, struct cs_geom *g, bool on);
/* emu_lists.c, for emu_begin.c: a compiled glBegin is open; a command refused there. */
bool cs_geom_rec_in_begin(const struct cs_geom *g);
void cs_geom_rec_refuse(struct cs_context *c, struct cs_geom *g, const char *name);
void cs_geom_lists_fini(struct cs_context *c, struct cs_geom *g);
/** While compiling: record one stream command (and its host call has been forwarded). */
void cs_geom_rec_op(struct cs_context *c, struct cs_geom *g, const struct cs_gop *op);
/** While compiling: record a complete draw (its host call is made by `forward` between
 * the item's host list being opened and closed).  Returns false if it could not. */
typedef void (*cs_geom_forward_fn)(struct cs_context *c, const void *args);
void cs_geom_rec_draw(struct cs_context *c, struct cs_geom *g, const struct cs_gop *ops, size_t n,
                      cs_geom_forward_fn forward, const void *args);
/** While compiling: a recorded glEnd has been forwarded to the host (the item is complete). */
void cs_geom_rec_forwarded(struct cs_context *c, struct cs_geom *g);
/** While compiling: open the item that vertex-producing commands go to (for callers that
 * forward the host call themselves after this). */
void cs_geom_rec_vertex_item(struct cs_context *c, struct cs_geom *g);

/* ---- emu_emit.c ---- */

/** The immediate-mode emission used when the host has no vertex arrays (GL 1.0). */
void cs_emu_emit_immediate(struct cs_context *c, GLenum mode, const struct cs_emu_vertex *v,
                           size_t n, unsigned attrs);
/** Set the host's current values to `cur` for the attributes in `attrs`. */
void cs_geom_restore_current(struct cs_context *c, struct cs_geom *g,
                             const struct cs_emu_vertex *cur, unsigned attrs);
/** Read the host's current values into `cur` (GL_CURRENT_COLOR, ..., per unit). */
void cs_geom_query_current(struct cs_context *c, struct cs_geom *g, struct cs_emu_vertex *cur);

/* ---- conversions (GL 2.1 table 2.9, as the host does them) ---- */

/* Mesa's immediate-mode conversions (main/macros.h): signed (2c+1)/(2^b−1), unsigned
 * c/(2^b−1), computed the way the host computes them so that the captured value is the host's
 * own to the bit. */
static inline GLfloat cs_b2f(GLbyte b) { return (2.0F * b + 1.0F) * (1.0F / 255.0F); }
static inline GLfloat cs_ub2f(GLubyte u) { return (GLfloat)u / 255.0F; }
static inline GLfloat cs_s2f(GLshort s) { return (2.0F * s + 1.0F) * (1.0F / 65535.0F); }
static inline GLfloat cs_us2f(GLushort s) { return (GLfloat)s * (1.0F / 65535.0F); }
static inline GLfloat cs_i2f(GLint i) { return (GLfloat)((2.0F * i + 1.0F) * (1.0F / 4294967294.0)); }
static inline GLfloat cs_ui2f(GLuint u) { return (GLfloat)(u * (1.0F / 4294967295.0)); }

/* The host's vertex fetch for normalized integer arrays (Mesa makes them UNORM/SNORM vertex
 * formats; measured through feedback on Mesa 22.3 llvmpipe, every 8- and 16-bit value and a
 * sweep of the 32-bit ones): a multiplication by the float reciprocal, signed values
 * max(c/(2^(b−1)−1), −1) (GL 4.2's rule, not immediate mode's (2c+1)/(2^b−1)), and 32-bit
 * unsigned values from their top 23 bits. */
static inline GLfloat cs_ub2f_array(GLubyte u) { return (GLfloat)u * (1.0F / 255.0F); }
static inline GLfloat cs_us2f_array(GLushort u) { return (GLfloat)u * (1.0F / 65535.0F); }
static inline GLfloat cs_ui2f_array(GLuint u) { return (GLfloat)(u >> 9) * (1.0F / 8388607.0F); }
static inline GLfloat cs_b2f_array(GLbyte b)
{
    GLfloat f = (GLfloat)b * (1.0F / 127.0F);
    return f < -1.0F ? -1.0F : f;
}
static inline GLfloat cs_s2f_array(GLshort s)
{
    GLfloat f = (GLfloat)s * (1.0F / 32767.0F);
    return f < -1.0F ? -1.0F : f;
}
static inline GLfloat cs_i2f_array(GLint i)
{
    GLfloat f = (GLfloat)i * (1.0F / 2147483647.0F);
    return f < -1.0F ? -1.0F : f;
}
