/* SPDX-License-Identifier: MIT */
/** \file log.c — loader errors (`cubeshim: error:`, once each), CUBESHIM_LOG, GL error state. */
#include "cs_layer.h"

#include <GL/glext.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pthread_mutex_t once_lock = PTHREAD_MUTEX_INITIALIZER;
#define MAX_ONCE 64
static char *once_keys[MAX_ONCE];
static int n_once;

void cs_error_once(const char *key, const char *fmt, ...)
{
    pthread_mutex_lock(&once_lock);
    for (int i = 0; i < n_once; i++) {
        if (strcmp(once_keys[i], key) == 0) {
            pthread_mutex_unlock(&once_lock);
            return;
        }
    }
    if (n_once < MAX_ONCE)
        once_keys[n_once++] = strdup(key);
    pthread_mutex_unlock(&once_lock);

    char line[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "cubeshim: error: %s\n", line);
}

void cs_missing(const char *name)
{
    cs_error_once(name, "%s: the host has no such function; the call does nothing", name);
}

static int log_level = -1;

int cs_log_level(void)
{
    if (log_level < 0) {
        const char *s = getenv("CUBESHIM_LOG");
        log_level = s && *s ? atoi(s) : 0;
        if (s && *s && log_level == 0 && strcmp(s, "0") != 0)
            log_level = 1;              /* CUBESHIM_LOG=yes, =true, ... */
    }
    return log_level;
}

void cs_log(int level, const char *fmt, ...)
{
    if (cs_log_level() < level)
        return;
    char line[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    fprintf(stderr, "cubeshim: %s\n", line);
}

/* ---------------------------------------------------------------------------------------- */
/* GL errors.  The layer raises errors for what it answers itself, and it sometimes has to read
 * the host's error flag to know whether a call it forwarded was accepted; either way the
 * application must see the first error, once, from its next glGetError. */

void cs_set_error(struct cs_context *ctx, GLenum err, const char *caller)
{
    if (!ctx || !err)
        return;
    /* GL 1.3, 2.5: "No other errors are recorded until GetError is called": an error the host
     * recorded before this one (a forwarded glPopMatrix that underflowed) is the first. */
    if (!ctx->error)
        cs_stash_host_error(ctx);
    if (!ctx->error)
        ctx->error = err;
    if (cs_log_level() >= 2) {
        char b[16];
        cs_log(2, "%s: %s", caller, cs_enum_name(err, b));
    }
}

/* Between glBegin and glEnd only a few commands are legal, and glGetError is not one of them
 * ("INVALID_OPERATION ... and the command is ignored"): there the layer must not ask. */
void cs_stash_host_error(struct cs_context *ctx)
{
    if (ctx->st.in_begin)
        return;
    /* A GL may hold several error flags; take them all so the next check sees only ours. */
    for (int i = 0; i < 8; i++) {
        GLenum e = ctx->host->glGetError();
        if (!e)
            break;
        if (!ctx->error)
            ctx->error = e;
    }
}

GLenum cs_host_error_after(struct cs_context *ctx)
{
    if (ctx->st.in_begin)
        return GL_INVALID_OPERATION;       /* the host refused it, and keeps the error itself */
    GLenum first = 0;
    for (int i = 0; i < 8; i++) {
        GLenum e = ctx->host->glGetError();
        if (!e)
            break;
        if (!first)
            first = e;
    }
    if (first && !ctx->error)
        ctx->error = first;
    return first;
}

const char *cs_enum_name(GLenum e, char buf[16])
{
    static const struct { GLenum e; const char *n; } names[] = {
        { GL_NO_ERROR, "GL_NO_ERROR" }, { GL_INVALID_ENUM, "GL_INVALID_ENUM" },
        { GL_INVALID_VALUE, "GL_INVALID_VALUE" }, { GL_INVALID_OPERATION, "GL_INVALID_OPERATION" },
        { GL_STACK_OVERFLOW, "GL_STACK_OVERFLOW" }, { GL_STACK_UNDERFLOW, "GL_STACK_UNDERFLOW" },
        { GL_OUT_OF_MEMORY, "GL_OUT_OF_MEMORY" },
        { GL_TEXTURE_1D, "GL_TEXTURE_1D" }, { GL_TEXTURE_2D, "GL_TEXTURE_2D" },
        { GL_TEXTURE_3D, "GL_TEXTURE_3D" }, { GL_TEXTURE_CUBE_MAP, "GL_TEXTURE_CUBE_MAP" },
        { GL_TEXTURE_CUBE_MAP_POSITIVE_X, "GL_TEXTURE_CUBE_MAP_POSITIVE_X" },
        { GL_TEXTURE_CUBE_MAP_NEGATIVE_X, "GL_TEXTURE_CUBE_MAP_NEGATIVE_X" },
        { GL_TEXTURE_CUBE_MAP_POSITIVE_Y, "GL_TEXTURE_CUBE_MAP_POSITIVE_Y" },
        { GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Y" },
        { GL_TEXTURE_CUBE_MAP_POSITIVE_Z, "GL_TEXTURE_CUBE_MAP_POSITIVE_Z" },
        { GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z" },
        { GL_PROXY_TEXTURE_CUBE_MAP, "GL_PROXY_TEXTURE_CUBE_MAP" },
        { GL_REFLECTION_MAP, "GL_REFLECTION_MAP" }, { GL_NORMAL_MAP, "GL_NORMAL_MAP" },
        { GL_S, "GL_S" }, { GL_T, "GL_T" }, { GL_R, "GL_R" }, { GL_Q, "GL_Q" },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].e == e)
            return names[i].n;
    snprintf(buf, 16, "0x%04X", e);
    return buf;
}
