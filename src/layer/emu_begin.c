/* SPDX-License-Identifier: MIT */
/** \file emu_begin.c — between glBegin and glEnd under emulation, what GL forbids there raises
 * INVALID_OPERATION and does nothing, exactly as on the host.
 *
 * GL 1.5, 2.6.3: "The only GL commands that are allowed within any Begin/End pairs are the
 * commands for specifying vertex coordinates, vertex color, normal coordinates, texture
 * coordinates, generic vertex attributes, and fog coordinates (Vertex, Color, SecondaryColor,
 * Index, Normal, TexCoord and MultiTexCoord, VertexAttrib, FogCoord), the ArrayElement command
 * (see section 2.8), the EvalCoord and EvalPoint commands (see section 5.1), commands for
 * specifying lighting material parameters (Material commands; see section 2.14.2), display
 * list invocation commands (CallList and CallLists; see section 5.4), and the EdgeFlag command.
 * Executing any other GL command between the execution of Begin and the corresponding
 * execution of End results in the error INVALID_OPERATION."
 *
 * Two rules cover every command:
 *   - the commands the layer intercepts: while a Begin is open (the host's own, GB_HOST, or
 *     the layer's capture, GB_CAPTURE) the thread's dispatch is switched to a table in which
 *     every forbidden slot refuses (cs_refuse_dispatch, generated) and the allowed ones are
 *     what they are outside (GB_HOST) or the capture hooks (GB_CAPTURE).  Switching is one
 *     pointer store at glBegin and glEnd: nothing per vertex, nothing per call outside.
 *   - the commands the layer does not intercept go straight to the host.  During a capture the
 *     host is kept inside an empty glBegin(GL_POINTS) of its own (no vertex reaches it: the
 *     vertex commands are the layer's), so the host refuses them itself, with its own errors.
 *     It is closed around the layer's own work (glArrayElement, glEvalCoord and glEvalPoint
 *     read host state; glEnd draws).
 * While a list is compiled, between a compiled glBegin and its glEnd, the commands that are
 * compiled (not the queries and the others 5.4 executes at once) are refused as Mesa does: the
 * list gets an INVALID_OPERATION for when it is called (and at once under
 * COMPILE_AND_EXECUTE), the command is dropped.
 */
#include "emu_geom.h"

#include <stdlib.h>
#include <string.h>

struct cs_geom_begin_tables {
    struct cs_dispatch host;       /* in_begin == GB_HOST */
    struct cs_dispatch capture;    /* in_begin == GB_CAPTURE */
    struct cs_dispatch compile;    /* compiling, inside a compiled glBegin */
    bool host_open;                /* our empty host glBegin(GL_POINTS) is open */
    CS_PFN_glBegin begin;          /* the hooks wrapped here */
    CS_PFN_glEnd end;
    CS_PFN_glCallList call_list;
    CS_PFN_glCallLists call_lists;
    CS_PFN_glEndList end_list;
};

void cs_refuse_in_begin(const char *name)
{
    struct cs_context *c = cs_ctx();
    struct cs_geom *g = cs_geom(c);
    if (g && cs_geom_rec_in_begin(g))
        cs_geom_rec_refuse(c, g, name);
    else
        cs_set_error(c, GL_INVALID_OPERATION, name);
}

/* The spec's list above, as command names: a family's name followed only by size, type and
 * form letters (glColor4ub, glVertexAttrib4Nub, glEdgeFlagv; not glColorMask or
 * glNormalPointer). */
static bool allowed_in_begin(const char *name)
{
    static const char *const family[] = {
        "glVertex", "glColor", "glSecondaryColor", "glIndex", "glNormal", "glTexCoord",
        "glMultiTexCoord", "glVertexAttrib", "glFogCoord", "glEvalCoord", "glEvalPoint",
        "glMaterial", "glEdgeFlag",
    };
    static const char *const single[] = { "glArrayElement", "glCallList", "glCallLists", "glEnd" };
    for (size_t i = 0; i < sizeof single / sizeof single[0]; i++)
        if (!strcmp(name, single[i]))
            return true;
    for (size_t i = 0; i < sizeof family / sizeof family[0]; i++) {
        size_t n = strlen(family[i]);
        if (!strncmp(name, family[i], n) && strspn(name + n, "1234bsifduvNIPL") == strlen(name + n))
            return true;
    }
    return false;
}

/* 5.4: the commands not compiled into display lists but executed at once, among those the
 * layer intercepts (queries, names, client state; framebuffer objects, GL 3.0). */
static bool executed_at_once(const char *name)
{
    static const char *const prefix[] = { "glGet", "glIs", "glGen", "glDelete", "glFramebuffer" };
    static const char *const single[] = {
        "glClientActiveTexture", "glPushClientAttrib", "glPopClientAttrib",
        "glAreTexturesResident", "glNewList", "glEndList",
    };
    for (size_t i = 0; i < sizeof single / sizeof single[0]; i++)
        if (!strcmp(name, single[i]))
            return true;
    for (size_t i = 0; i < sizeof prefix / sizeof prefix[0]; i++)
        if (!strncmp(name, prefix[i], strlen(prefix[i])))
            return true;
    return false;
}

/* ---------------------------------------------------------------------------------------- */
/* Following the program's Begin/End */

static void host_close(struct cs_context *c, struct cs_geom_begin_tables *t)
{
    if (t->host_open) {
        t->host_open = false;
        c->host->glEnd();
    }
}

/* After anything that may open or close a Begin: the dispatch and the host follow. */
static void sync(struct cs_context *c, struct cs_geom *g)
{
    struct cs_geom_begin_tables *t = g->begin_tables;
    if (g->rec) {
        cs_cur = cs_geom_rec_in_begin(g) ? &t->compile : &c->dispatch;
        return;
    }
    if (g->in_begin == GB_CAPTURE) {
        if (!t->host_open) {
            cs_stash_host_error(c);     /* as in w_glBegin: a list may have opened the capture */
            t->host_open = true;
            c->host->glBegin(GL_POINTS);
        }
        cs_cur = &t->capture;
    } else {
        host_close(c, t);
        cs_cur = g->in_begin == GB_HOST ? &t->host : &c->dispatch;
    }
    /* The layer's own error checks know not to ask the host in there (log.c). */
    c->st.in_begin = g->in_begin != GB_NONE;
}

#define HOOK_CTX struct cs_context *c = cs_ctx(); struct cs_geom *g = cs_geom(c)

/* The modes a host glBegin may accept (2.6.1; GL 3.2 adjacency, GL 4.0 patches). */
static bool begin_mode(GLenum mode)
{
    return mode <= GL_POLYGON || mode == GL_PATCHES ||
           (mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY);
}

static void GLAPIENTRY w_glBegin(GLenum mode)
{
    HOOK_CTX;
    /* GL 1.3, 2.5: "No other errors are recorded until GetError is called".  Inside the
     * Begin the layer records its refusals without asking the host, so what the host holds
     * from before (a forwarded glPopMatrix that underflowed) is taken now, and stays first. */
    if (g->in_begin == GB_NONE)
        cs_stash_host_error(c);
    g->begin_tables->begin(mode);
    /* A mode the host refused (INVALID_ENUM) opened nothing. */
    if (g->in_begin == GB_HOST && !begin_mode(mode))
        g->in_begin = GB_NONE;
    sync(c, g);
}

static void GLAPIENTRY w_glEnd(void)
{
    HOOK_CTX;
    host_close(c, g->begin_tables);
    g->begin_tables->end();
    sync(c, g);
}

/* A list may open a Begin (or close one, and draw: the host's Begin is closed meanwhile, and
 * opened around each host segment the list runs inside the capture, cs_geom_host_begin_hold). */
static void GLAPIENTRY w_glCallList(GLuint list)
{
    HOOK_CTX;
    host_close(c, g->begin_tables);
    g->begin_tables->call_list(list);
    sync(c, g);
}

static void GLAPIENTRY w_glEndList(void)
{
    HOOK_CTX;
    g->begin_tables->end_list();
    sync(c, g);
}

static void GLAPIENTRY w_glCallLists(GLsizei n, GLenum type, const void *lists)
{
    HOOK_CTX;
    host_close(c, g->begin_tables);
    g->begin_tables->call_lists(n, type, lists);
    sync(c, g);
}

void cs_geom_host_begin_hold(struct cs_context *c, struct cs_geom *g, bool on)
{
    struct cs_geom_begin_tables *t = g->begin_tables;
    if (!t || t->host_open == on)
        return;
    t->host_open = on;
    if (on)
        c->host->glBegin(GL_POINTS);
    else
        c->host->glEnd();
}

/* glGetError is not allowed either: Mesa answers 0 and records INVALID_OPERATION. */
static GLenum GLAPIENTRY in_begin_glGetError(void)
{
    cs_refuse_in_begin("glGetError");
    return 0;
}

/* Capture hooks that read host state: the host's Begin is closed around them.  During a
 * capture c->dispatch holds the capture hooks (cs_geom_swap). */
#define PAUSED(name)                                                                          \
    static void GLAPIENTRY paused_##name CS_PARAMS_##name                                     \
    {                                                                                         \
        HOOK_CTX;                                                                             \
        host_close(c, g->begin_tables);                                                       \
        c->dispatch.name CS_ARGS_##name;                                                      \
        sync(c, g);                                                                           \
    }
PAUSED(glArrayElement)
PAUSED(glEvalCoord1f) PAUSED(glEvalCoord1fv) PAUSED(glEvalCoord1d) PAUSED(glEvalCoord1dv)
PAUSED(glEvalCoord2f) PAUSED(glEvalCoord2fv) PAUSED(glEvalCoord2d) PAUSED(glEvalCoord2dv)
PAUSED(glEvalPoint1) PAUSED(glEvalPoint2)
#undef PAUSED

/* ---------------------------------------------------------------------------------------- */
/* Tables */

static void build_tables(struct cs_geom *g, struct cs_geom_begin_tables *t,
                         const struct cs_dispatch *d)
{
    void *const *out = (void *const *)d;
    void *const *refuse = (void *const *)&cs_refuse_dispatch;
    void **host = (void **)&t->host;
    for (int i = 0; i < CS_DISPATCH_COUNT; i++)
        host[i] = allowed_in_begin(cs_dispatch_names[i]) ? out[i] : refuse[i];
    t->host.glGetError = in_begin_glGetError;
    t->capture = t->host;
    void **cap = (void **)&t->capture;
    for (unsigned k = 0; k < g->nslots; k++) {
        size_t i = g->slot_off[k] / sizeof(void *);
        if (i < CS_DISPATCH_COUNT && allowed_in_begin(cs_dispatch_names[i]))
            cap[i] = g->slot_hook[k];
    }
#define SLOT(name) (offsetof(struct cs_dispatch, name) / sizeof(void *))
#define PAUSE(name)                                                                           \
    do {                                                                                      \
        if (cap[SLOT(name)] != refuse[SLOT(name)])                                            \
            t->capture.name = paused_##name;                                                  \
    } while (0)
    PAUSE(glArrayElement);
    PAUSE(glEvalCoord1f); PAUSE(glEvalCoord1fv); PAUSE(glEvalCoord1d); PAUSE(glEvalCoord1dv);
    PAUSE(glEvalCoord2f); PAUSE(glEvalCoord2fv); PAUSE(glEvalCoord2d); PAUSE(glEvalCoord2dv);
    PAUSE(glEvalPoint1); PAUSE(glEvalPoint2);
#undef PAUSE
#undef SLOT
    /* Compiling: the recording hooks (the capture's slots), what executes at once as it is. */
    t->compile = t->capture;
    void **comp = (void **)&t->compile;
    for (int i = 0; i < CS_DISPATCH_COUNT; i++)
        if (executed_at_once(cs_dispatch_names[i]) ||
            (allowed_in_begin(cs_dispatch_names[i]) && comp[i] != refuse[i]))
            comp[i] = out[i];
    for (unsigned k = 0; k < g->nslots; k++) {
        size_t i = g->slot_off[k] / sizeof(void *);
        if (i < CS_DISPATCH_COUNT && allowed_in_begin(cs_dispatch_names[i]))
            comp[i] = g->slot_hook[k];
    }
}

void cs_geom_begin_install(struct cs_context *c, struct cs_dispatch *d)
{
    struct cs_geom *g = cs_geom(c);
    struct cs_geom_begin_tables *t = g->begin_tables;
    if (!t && !(t = g->begin_tables = calloc(1, sizeof *t))) {
        cs_error_once("oom-begin", "out of memory; commands between glBegin and glEnd are not "
                      "checked");
        return;
    }
    if (!d->glBegin || !d->glEnd || !d->glCallList || !d->glCallLists || !d->glEndList)
        return;
    /* Wrap once (an attach again finds our wrappers in place when nothing re-hooked them). */
    if (d->glBegin != w_glBegin) { t->begin = d->glBegin; d->glBegin = w_glBegin; }
    if (d->glEnd != w_glEnd) { t->end = d->glEnd; d->glEnd = w_glEnd; }
    if (d->glCallList != w_glCallList) {
        t->call_list = d->glCallList;
        d->glCallList = w_glCallList;
    }
    if (d->glEndList != w_glEndList) { t->end_list = d->glEndList; d->glEndList = w_glEndList; }
    if (d->glCallLists != w_glCallLists) {
        t->call_lists = d->glCallLists;
        d->glCallLists = w_glCallLists;
    }
    build_tables(g, t, d);
}

void cs_geom_begin_fini(struct cs_context *c, struct cs_geom *g)
{
    struct cs_geom_begin_tables *t = g->begin_tables;
    if (!t)
        return;
    if (cs_cur == &t->host || cs_cur == &t->capture)
        cs_cur = &c->dispatch;
    free(t);
    g->begin_tables = NULL;
}
