/* SPDX-License-Identifier: MIT */
/** \file clip_probe.c — the host's GL_QUADS split and GL_QUAD_STRIP order, by rendering a textured quad into a framebuffer object.
 *
 * GL leaves a quadrilateral's triangulation to the implementation.  Mesa 22.3's llvmpipe splits
 * the quads of a glBegin/glDrawArrays draw along 0-2 when the draw takes its own path, along 1-3
 * (the draw module's decomposition) when the draw needs clipping, is flat-shaded and lit,
 * stippled, or comes from glDrawElements or a display list; softpipe always along 1-3.  The
 * probe draws one quad per case with a texture coordinate that only v2 has, so the texel
 * sampled near the centre tells the split.
 *
 * A quad strip's quads are split along (i, i+3) everywhere, but the two triangles come in one
 * order on the host's direct path and in the other through the draw module's pipeline stages
 * (clipping, stipple; softpipe also polygon offset and two-sided lighting).  The order shows
 * where the triangles overlap: the probe draws a concave quad whose triangles overlap, each
 * sampling its own texel there (regress/clip-quad-strip-triangle-order).  It all runs once per
 * renderer (cached), in a fresh context.
 */
#include "clip_probe.h"

#include <GL/glext.h>
#include <pthread.h>
#include <string.h>

#define SIZE 8

struct shape {
    GLenum mode;
    GLsizei count, clipped_count;     /* vertices drawn; with those outside the view volume */
    GLfloat pos[8][2], tex[8][2];
    GLint px, py;                     /* the pixel that tells */
};

/* The quad, and a second one outside the view volume (its presence makes the draw need
 * clipping).  Only v2 has s = 1: at (0.625, 0.125) a split along 0-2 samples s = 0.57 (the
 * white texel), one along 1-3 s = 0.42 (the black one); this holds under flat shading too. */
static const struct shape quads = {
    GL_QUADS, 4, 8,
    { { -0.9f, -0.9f }, { 0.9f, -0.9f }, { 0.9f, 0.9f }, { -0.9f, 0.9f },
      { 2, 2 }, { 3, 2 }, { 3, 3 }, { 2, 3 } },
    { { 0, 0.5f }, { 0, 0.5f }, { 0.999f, 0.5f }, { 0, 0.5f },
      { 0, 0.5f }, { 0, 0.5f }, { 0, 0.5f }, { 0, 0.5f } },
    6, 4,
};

/* A concave quad v0 v1 v3 v2 (v2 inside triangle v0 v1 v3), split along v0-v3 into A = (v0, v1,
 * v3) and B = (v2, v0, v3), B inside A; then a quad (v2, v3, v4, v4) reaching outside the view
 * volume, away from the pixel.  At (0.125, -0.125) A samples s = 0.57 (white), B s = 0.40
 * (black): white means A was drawn last, the pipeline's order. */
static const struct shape strip = {
    GL_QUAD_STRIP, 4, 6,
    { { -0.9f, -0.9f }, { 0.9f, -0.9f }, { 0.6f, -0.6f }, { 0.9f, 0.9f }, { 3, 0.3f }, { 3, 0.3f } },
    { { 0.5f, 0.5f }, { 1, 0.5f }, { 0, 0.5f }, { 0.5f, 0.5f }, { 0.5f, 0.5f }, { 0.5f, 0.5f } },
    4, 3,
};

enum path { P_ARRAYS, P_CLIPPED, P_ELEMENTS, P_LIST, P_FLAT_LIT, P_STIPPLE, P_OFFSET, P_TWO_SIDE };

/* The material's initial values (GL 1.3, table 6.9), put back after the lit probes. */
static void default_material(const struct cs_host *h)
{
    static const GLfloat ambient[4] = { 0.2f, 0.2f, 0.2f, 1 }, diffuse[4] = { 0.8f, 0.8f, 0.8f, 1 };
    static const GLfloat black[4] = { 0, 0, 0, 1 };
    h->glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    h->glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    h->glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    h->glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    h->glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
}

/* Lit colour = emission = the current colour, white, on both sides. */
static void lit(const struct cs_host *h, bool on)
{
    if (on) {
        h->glEnable(GL_LIGHTING);
        h->glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
        h->glEnable(GL_COLOR_MATERIAL);
        return;
    }
    h->glDisable(GL_COLOR_MATERIAL);        /* first: ColorMaterial would copy the colour */
    h->glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    h->glDisable(GL_LIGHTING);
    default_material(h);
}

static void state(const struct cs_host *h, enum path path, bool on)
{
    switch (path) {
    case P_FLAT_LIT:
        h->glShadeModel(on ? GL_FLAT : GL_SMOOTH);
        lit(h, on);
        break;
    case P_TWO_SIDE:
        h->glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, on);
        lit(h, on);
        break;
    case P_STIPPLE:
        (on ? h->glEnable : h->glDisable)(GL_POLYGON_STIPPLE);
        break;
    case P_OFFSET:
        h->glPolygonOffset(on, on);
        (on ? h->glEnable : h->glDisable)(GL_POLYGON_OFFSET_FILL);
        break;
    default:
        break;
    }
}

static void draw(const struct cs_host *h, const struct shape *sh, enum path path)
{
    static const GLushort idx[4] = { 0, 1, 2, 3 };
    state(h, path, true);
    if (path == P_LIST) {
        GLuint list = h->glGenLists(1);
        h->glNewList(list, GL_COMPILE);
        h->glBegin(sh->mode);
        for (int i = 0; i < sh->count; i++) {
            h->glTexCoord2fv(sh->tex[i]);
            h->glVertex2fv(sh->pos[i]);
        }
        h->glEnd();
        h->glEndList();
        h->glCallList(list);
        h->glDeleteLists(list, 1);
    } else {
        h->glEnableClientState(GL_VERTEX_ARRAY);
        h->glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        h->glVertexPointer(2, GL_FLOAT, 0, sh->pos);
        h->glTexCoordPointer(2, GL_FLOAT, 0, sh->tex);
        if (path == P_ELEMENTS)
            h->glDrawElements(sh->mode, sh->count, GL_UNSIGNED_SHORT, idx);
        else
            h->glDrawArrays(sh->mode, 0, path == P_CLIPPED ? sh->clipped_count : sh->count);
        h->glDisableClientState(GL_VERTEX_ARRAY);
        h->glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    state(h, path, false);
    const GLfloat zero[4] = { 0, 0, 0, 1 };
    h->glTexCoord4fv(zero);
}

/* Does the pixel that tells show the white texel? */
static bool white(const struct cs_host *h, const struct shape *sh, enum path path)
{
    GLubyte px[4] = { 0, 0, 0, 0 };
    h->glClear(GL_COLOR_BUFFER_BIT);
    draw(h, sh, path);
    h->glReadPixels(sh->px, sh->py, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return px[0] > 128;
}

static void probe_paths(const struct cs_host *h, const struct shape *sh, bool when_white,
                        struct clip_path_rule *r)
{
    r->arrays = white(h, sh, P_ARRAYS) == when_white;
    r->arrays_clipped = white(h, sh, P_CLIPPED) == when_white;
    r->elements = white(h, sh, P_ELEMENTS) == when_white;
    r->list = white(h, sh, P_LIST) == when_white;
    r->flat_lit = white(h, sh, P_FLAT_LIT) == when_white;
    r->stipple = white(h, sh, P_STIPPLE) == when_white;
    r->offset = white(h, sh, P_OFFSET) == when_white;
    r->two_side = white(h, sh, P_TWO_SIDE) == when_white;
}

/* A 2x1 texture, black then white, sampled NEAREST and modulating white. */
static GLuint make_texture(const struct cs_host *h)
{
    static const GLubyte texels[8] = { 0, 0, 0, 255, 255, 255, 255, 255 };
    GLuint t = 0;
    h->glGenTextures(1, &t);
    h->glBindTexture(GL_TEXTURE_2D, t);
    h->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    h->glEnable(GL_TEXTURE_2D);
    return t;
}

static void run(struct cs_context *c, struct clip_quad_rule *r)
{
    const struct cs_host *h = c->host;
    if (c->info.major < 3 || !h->glGenFramebuffers || !h->glGenRenderbuffers)
        return;
    GLint viewport[4], fbo = 0;
    GLfloat clear[4];
    h->glGetIntegerv(GL_VIEWPORT, viewport);
    h->glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
    h->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    GLuint fb = 0, rb = 0;
    h->glGenFramebuffers(1, &fb);
    h->glGenRenderbuffers(1, &rb);
    h->glBindRenderbuffer(GL_RENDERBUFFER, rb);
    h->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, SIZE, SIZE);
    h->glBindFramebuffer(GL_FRAMEBUFFER, fb);
    h->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (h->glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
        GLuint tex = make_texture(h);
        h->glViewport(0, 0, SIZE, SIZE);
        h->glClearColor(0, 0, 0, 0);
        probe_paths(h, &quads, true, &r->quads);      /* white: split along 0-2 */
        probe_paths(h, &strip, false, &r->strip);     /* black: (i, i+1, i+3) drawn first */
        r->known = true;
        h->glDisable(GL_TEXTURE_2D);
        h->glBindTexture(GL_TEXTURE_2D, 0);
        h->glDeleteTextures(1, &tex);
    }
    h->glBindFramebuffer(GL_FRAMEBUFFER, (GLuint)fbo);
    h->glDeleteFramebuffers(1, &fb);
    h->glBindRenderbuffer(GL_RENDERBUFFER, 0);
    h->glDeleteRenderbuffers(1, &rb);
    h->glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    h->glClearColor(clear[0], clear[1], clear[2], clear[3]);
    while (h->glGetError() != GL_NO_ERROR)
        ;
}

/* One answer per renderer and version string. */
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;
static struct { char renderer[160], version[160]; struct clip_quad_rule rule; } cache[4];
static int ncache;

void clip_probe_quads(struct cs_context *c, struct clip_quad_rule *r)
{
    memset(r, 0, sizeof *r);
    pthread_mutex_lock(&cache_lock);
    for (int i = 0; i < ncache; i++)
        if (!strcmp(cache[i].renderer, c->info.renderer) && !strcmp(cache[i].version, c->info.version)) {
            *r = cache[i].rule;
            pthread_mutex_unlock(&cache_lock);
            return;
        }
    pthread_mutex_unlock(&cache_lock);
    cs_stash_host_error(c);
    run(c, r);
    pthread_mutex_lock(&cache_lock);
    if (ncache < 4) {
        memcpy(cache[ncache].renderer, c->info.renderer, sizeof cache[0].renderer);
        memcpy(cache[ncache].version, c->info.version, sizeof cache[0].version);
        cache[ncache++].rule = *r;
    }
    pthread_mutex_unlock(&cache_lock);
    const struct clip_path_rule *q = &r->quads, *t = &r->strip;
    cs_log(2, "clip: host splits GL_QUADS along 0-2 / draws a quad strip's (i,i+1,i+3) first for "
              "arrays %d/%d, arrays needing clipping %d/%d, elements %d/%d, lists %d/%d, flat and "
              "lit %d/%d, stippled %d/%d, offset %d/%d, two-sided %d/%d", q->arrays, t->arrays,
           q->arrays_clipped, t->arrays_clipped, q->elements, t->elements, q->list, t->list,
           q->flat_lit, t->flat_lit, q->stipple, t->stipple, q->offset, t->offset, q->two_side,
           t->two_side);
}
