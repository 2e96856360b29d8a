/* SPDX-License-Identifier: MIT */
/** \file dt_internal.h — what the executor's files share: the op table's entry type, argument
 * accessors, result printers, texel patterns, and the geometry ops of dt_draw.c. */
#ifndef DT_INTERNAL_H
#define DT_INTERNAL_H

#include "dt.h"

#include <GL/gl.h>

struct xstate {
    const struct dt_exec_opts *o;
    struct dt_buf *res;
};

struct xentry {
    const char *name;
    int min_args;
    void (*fn)(const struct dt_op *op, struct xstate *x);
    int draw;
};

/* Argument k of an op as an enum, a signed integer, an unsigned integer. */
#define E(op, k) ((GLenum)(op)->i[k])
#define I(op, k) ((GLint)(op)->i[k])
#define U(op, k) ((GLuint)(op)->i[k])

void res_ints(struct dt_buf *res, const char *key, const GLint *v, int n);
const void *dt_texels(long pat, GLenum target, long w, long h, long d, GLenum fmt, GLenum type,
                      int mask);

void dt_x_prim(const struct dt_op *op, struct xstate *x);
void dt_x_sphere(const struct dt_op *op, struct xstate *x);
void dt_x_rect(const struct dt_op *op, struct xstate *x);
void dt_x_arrays(const struct dt_op *op, struct xstate *x);
void dt_x_bad_in_begin(const struct dt_op *op, struct xstate *x);

#endif
