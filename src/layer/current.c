/* SPDX-License-Identifier: MIT */
/** \file current.c — the host's current values read, all of them, and then set again.
 *
 * GL 1.3, 2.7: "The current values are the last ones specified"; 6.1.14: PopAttrib restores
 * "the values of the state variables" saved by PushAttrib.  Mesa 22.3 can still draw with a
 * current value from before a glPopAttrib(CURRENT_BIT) though glGet reports the restored one
 * (tests/difftest rule D9, seeds 4553 and 6973): setting the reported values again makes it
 * draw with them.  Every value is read before any is set: once one is set, Mesa's next query
 * takes the stale ones into the reported state too.  Both backends use it (native after such a
 * pop, the emulation after its own).
 */
#include "cs_layer.h"

struct current {
    GLfloat normal[4], color[4], secondary[4], fog[4], tex[CS_MAX_UNITS][4];
    GLboolean edge;
    GLint units, active;
};

static bool has_v14(const struct cs_context *c)
{
    return c->info.major > 1 || c->info.minor >= 4;
}

static bool has_multi(const struct cs_context *c)
{
    return c->info.multitexture && c->host->glActiveTexture && c->host->glMultiTexCoord4fv;
}

static void read_current(struct cs_context *c, struct current *cur)
{
    const struct cs_host *h = c->host;
    bool multi = has_multi(c);
    h->glGetFloatv(GL_CURRENT_NORMAL, cur->normal);
    h->glGetFloatv(GL_CURRENT_COLOR, cur->color);
    if (has_v14(c)) {
        h->glGetFloatv(GL_CURRENT_SECONDARY_COLOR, cur->secondary);
        h->glGetFloatv(GL_CURRENT_FOG_COORD, cur->fog);
    }
    h->glGetBooleanv(GL_EDGE_FLAG, &cur->edge);
    cur->active = GL_TEXTURE0;
    cur->units = 1;
    if (multi) {
        h->glGetIntegerv(GL_ACTIVE_TEXTURE, &cur->active);
        h->glGetIntegerv(GL_MAX_TEXTURE_COORDS, &cur->units);
    }
    cur->units = cur->units < CS_MAX_UNITS ? cur->units : CS_MAX_UNITS;
    for (GLint u = 0; u < cur->units; u++) {
        if (multi)
            h->glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        h->glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur->tex[u]);
    }
    if (multi)
        h->glActiveTexture((GLenum)cur->active);
}

static void set_current(struct cs_context *c, const struct current *cur)
{
    const struct cs_host *h = c->host;
    bool multi = has_multi(c);
    h->glNormal3fv(cur->normal);
    h->glColor4fv(cur->color);
    if (has_v14(c)) {
        h->glSecondaryColor3fv(cur->secondary);
        h->glFogCoordf(cur->fog[0]);
    }
    h->glEdgeFlag(cur->edge);
    for (GLint u = 0; u < cur->units; u++) {
        if (multi)
            h->glMultiTexCoord4fv(GL_TEXTURE0 + (GLenum)u, cur->tex[u]);
        else
            h->glTexCoord4fv(cur->tex[u]);
    }
}

void cs_host_reissue_current(struct cs_context *c)
{
    struct current cur = { .edge = GL_TRUE };
    read_current(c, &cur);
    set_current(c, &cur);
}
