/* SPDX-License-Identifier: MIT */
/** \file emu_emit.c — sending captured vertices to the host, and the host's current values.
 *
 * cs_emu_emit() draws from the layer's memory through host client arrays, bracketed by
 * glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT)/glPopClientAttrib so that the program's array
 * state (pointers, enables, client active unit) is untouched; the array and element buffer
 * bindings are set to 0 around it and put back explicitly.  Within a capture's draw, a capture
 * that came from glDrawElements or a display list is emitted indexed, as the host draws those.  A host without vertex arrays (GL
 * 1.0) gets the same vertices through glBegin/glEnd.
 */
#include "emu_geom.h"

#include <stdlib.h>
#include <string.h>

static bool has_arrays(const struct cs_context *c)
{
    return c->info.major > 1 || c->info.minor >= 1;
}

static bool multitexture(const struct cs_context *c)
{
    return c->info.multitexture && c->host->glActiveTexture && c->host->glClientActiveTexture;
}

/* ---------------------------------------------------------------------------------------- */
/* Current values */

void cs_geom_query_current(struct cs_context *c, struct cs_geom *g, struct cs_emu_vertex *cur)
{
    const struct cs_host *h = c->host;
    GLfloat t[4] = { 0, 0, 0, 1 };
    memset(cur, 0, sizeof *cur);
    cur->pos[3] = 1;
    h->glGetFloatv(GL_CURRENT_COLOR, cur->color);
    h->glGetFloatv(GL_CURRENT_NORMAL, t);
    memcpy(cur->normal, t, sizeof cur->normal);
    if (g->version >= 14) {
        h->glGetFloatv(GL_CURRENT_SECONDARY_COLOR, t);
        memcpy(cur->secondary, t, sizeof cur->secondary);
        h->glGetFloatv(GL_CURRENT_FOG_COORD, &cur->fog);
    }
    GLboolean e = GL_TRUE;
    h->glGetBooleanv(GL_EDGE_FLAG, &e);
    cur->edge = e ? 1.0F : 0.0F;
    for (unsigned u = 1; u < CS_EMU_UNITS; u++)
        cur->tex[u][3] = 1;
    if (!multitexture(c) || g->nunits < 2) {
        h->glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur->tex[0]);
        return;
    }
    GLint active = GL_TEXTURE0;
    h->glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (unsigned u = 0; u < g->nunits; u++) {
        h->glActiveTexture(GL_TEXTURE0 + u);
        h->glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur->tex[u]);
    }
    h->glActiveTexture((GLenum)active);
}

void cs_geom_restore_current(struct cs_context *c, struct cs_geom *g,
                             const struct cs_emu_vertex *cur, unsigned attrs)
{
    const struct cs_host *h = c->host;
    if (attrs & CS_ATTR_NORMAL)
        h->glNormal3fv(cur->normal);
    if (attrs & CS_ATTR_COLOR)
        h->glColor4fv(cur->color);
    if ((attrs & CS_ATTR_SECONDARY) && g->version >= 14)
        h->glSecondaryColor3fv(cur->secondary);
    if ((attrs & CS_ATTR_FOG) && g->version >= 14)
        h->glFogCoordf(cur->fog);
    if (attrs & CS_ATTR_EDGE)
        h->glEdgeFlag(cur->edge != 0.0F);
    unsigned tex = (attrs >> 8) & ((1u << g->nunits) - 1);
    for (unsigned u = 0; tex >> u; u++) {
        if (!(tex & (1u << u)))
            continue;
        if (multitexture(c))
            h->glMultiTexCoord4fv(GL_TEXTURE0 + u, cur->tex[u]);
        else if (u == 0)
            h->glTexCoord4fv(cur->tex[0]);
    }
}

/* ---------------------------------------------------------------------------------------- */
/* Emission */

void cs_emu_emit_immediate(struct cs_context *c, GLenum mode, const struct cs_emu_vertex *v,
                           size_t n, unsigned attrs)
{
    const struct cs_host *h = c->host;
    struct cs_geom *g = cs_geom(c);
    unsigned units = g ? g->nunits : 1;
    bool mt = multitexture(c);
    h->glBegin(mode);
    for (size_t i = 0; i < n; i++) {
        const struct cs_emu_vertex *p = &v[i];
        if (attrs & CS_ATTR_NORMAL)
            h->glNormal3fv(p->normal);
        if (attrs & CS_ATTR_COLOR)
            h->glColor4fv(p->color);
        if ((attrs & CS_ATTR_SECONDARY) && h->glSecondaryColor3fv)
            h->glSecondaryColor3fv(p->secondary);
        if ((attrs & CS_ATTR_FOG) && h->glFogCoordf)
            h->glFogCoordf(p->fog);
        if (attrs & CS_ATTR_EDGE)
            h->glEdgeFlag(p->edge != 0.0F);
        for (unsigned u = 0; u < units; u++) {
            if (!(attrs & (CS_ATTR_TEX0 << u)))
                continue;
            if (mt)
                h->glMultiTexCoord4fv(GL_TEXTURE0 + u, p->tex[u]);
            else if (u == 0)
                h->glTexCoord4fv(p->tex[0]);
        }
        h->glVertex4fv(p->pos);
    }
    h->glEnd();
    if (g)
        g->emitted |= attrs;
}

/* One client array from our vertices, or that array off. */
static void client_array(const struct cs_host *h, GLenum array, bool on)
{
    (on ? h->glEnableClientState : h->glDisableClientState)(array);
}

static void set_arrays(struct cs_context *c, struct cs_geom *g, const struct cs_emu_vertex *v,
                       size_t n, unsigned attrs)
{
    const struct cs_host *h = c->host;
    const GLsizei stride = (GLsizei)sizeof *v;
    h->glVertexPointer(4, GL_FLOAT, stride, v->pos);
    client_array(h, GL_VERTEX_ARRAY, true);
    if (attrs & CS_ATTR_NORMAL)
        h->glNormalPointer(GL_FLOAT, stride, v->normal);
    client_array(h, GL_NORMAL_ARRAY, attrs & CS_ATTR_NORMAL);
    if (attrs & CS_ATTR_COLOR)
        h->glColorPointer(4, GL_FLOAT, stride, v->color);
    client_array(h, GL_COLOR_ARRAY, attrs & CS_ATTR_COLOR);
    client_array(h, GL_INDEX_ARRAY, false);
    if (g->version >= 14) {
        if (attrs & CS_ATTR_SECONDARY)
            h->glSecondaryColorPointer(3, GL_FLOAT, stride, v->secondary);
        client_array(h, GL_SECONDARY_COLOR_ARRAY, attrs & CS_ATTR_SECONDARY);
        if (attrs & CS_ATTR_FOG)
            h->glFogCoordPointer(GL_FLOAT, stride, &v->fog);
        client_array(h, GL_FOG_COORD_ARRAY, attrs & CS_ATTR_FOG);
    }
    GLboolean *e = NULL;
    if ((attrs & CS_ATTR_EDGE) && n) {
        if (n > g->edges_cap) {
            GLboolean *p = realloc(g->edges, n);
            if (p) {
                g->edges = p;
                g->edges_cap = n;
            }
        }
        if (n <= g->edges_cap) {
            e = g->edges;
            for (size_t i = 0; i < n; i++)
                e[i] = v[i].edge != 0.0F;
            h->glEdgeFlagPointer(0, e);
        }
    }
    client_array(h, GL_EDGE_FLAG_ARRAY, e != NULL);
}

static void set_texcoord_arrays(struct cs_context *c, struct cs_geom *g,
                                const struct cs_emu_vertex *v, unsigned attrs)
{
    const struct cs_host *h = c->host;
    const GLsizei stride = (GLsizei)sizeof *v;
    if (!multitexture(c)) {
        if (attrs & CS_ATTR_TEX0)
            h->glTexCoordPointer(4, GL_FLOAT, stride, v->tex[0]);
        client_array(h, GL_TEXTURE_COORD_ARRAY, attrs & CS_ATTR_TEX0);
        return;
    }
    for (unsigned u = 0; u < g->nunits; u++) {
        bool on = attrs & (CS_ATTR_TEX0 << u);
        h->glClientActiveTexture(GL_TEXTURE0 + u);
        if (on)
            h->glTexCoordPointer(4, GL_FLOAT, stride, v->tex[u]);
        client_array(h, GL_TEXTURE_COORD_ARRAY, on);
    }
}

/* 0, 1, ..., n − 1.  The host triangulates indexed draws (its display lists draw indexed too)
 * otherwise than plain ones: llvmpipe splits the quads of glDrawElements along 1-3, those of
 * glBegin and glDrawArrays along 0-2.  Emitting a capture the way it came keeps the split. */
static const GLuint *identity_indices(struct cs_geom *g, size_t n)
{
    if (n > g->ident_n) {
        GLuint *p = realloc(g->ident, n * sizeof *p);
        if (!p)
            return NULL;
        for (size_t i = g->ident_n; i < n; i++)
            p[i] = (GLuint)i;
        g->ident = p;
        g->ident_n = n;
    }
    return g->ident;
}

void cs_emu_emit(struct cs_context *c, GLenum mode, const struct cs_emu_vertex *v, size_t n,
                 unsigned attrs)
{
    struct cs_geom *g = cs_geom(c);
    if (!n || !v || !g)
        return;
    if (!has_arrays(c)) {
        cs_emu_emit_immediate(c, mode, v, n, attrs);
        return;
    }
    const struct cs_host *h = c->host;
    struct cs_emu_client_save saved;
    cs_emu_client_draw_begin(c, &saved);
    set_arrays(c, g, v, n, attrs);
    set_texcoord_arrays(c, g, v, attrs);
    const GLuint *idx = NULL;
    if (g->source == CS_SOURCE_ELEMENTS || g->source == CS_SOURCE_LIST)
        idx = identity_indices(g, n);
    if (idx)
        h->glDrawElements(mode, (GLsizei)n, GL_UNSIGNED_INT, idx);
    else
        h->glDrawArrays(mode, 0, (GLsizei)n);
    cs_emu_client_draw_end(c, &saved);
    g->emitted |= attrs;
}

void cs_emu_client_draw_begin(struct cs_context *c, struct cs_emu_client_save *s)
{
    const struct cs_host *h = c->host;
    *s = (struct cs_emu_client_save){ 0, 0, GL_TEXTURE0 };
    if (c->info.major > 1 || c->info.minor >= 5) {
        h->glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &s->array_buf);
        h->glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &s->element_buf);
    }
    if (multitexture(c))
        h->glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &s->client_unit);
    h->glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    if (s->array_buf)
        h->glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (s->element_buf)
        h->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    /* A compatibility context takes an enabled generic array 0 as the vertex position. */
    if (c->info.major >= 2) {
        GLint generic0 = 0;
        h->glGetVertexAttribiv(0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &generic0);
        if (generic0)
            h->glDisableVertexAttribArray(0);
    }
}

void cs_emu_client_draw_end(struct cs_context *c, const struct cs_emu_client_save *s)
{
    const struct cs_host *h = c->host;
    h->glPopClientAttrib();
    if (multitexture(c))
        h->glClientActiveTexture((GLenum)s->client_unit);
    if (s->array_buf)
        h->glBindBuffer(GL_ARRAY_BUFFER, (GLuint)s->array_buf);
    if (s->element_buf)
        h->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, (GLuint)s->element_buf);
}
