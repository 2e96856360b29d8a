/* SPDX-License-Identifier: MIT */
/** \file clip_probe.h — how the host triangulates GL_QUADS and GL_QUAD_STRIP, learnt by rendering at attach time. */
#pragma once

#include "cs_layer.h"

/** One yes/no answer of the host per way a program draws: glBegin/glDrawArrays (arrays),
 * the same with a vertex outside the view volume, glDrawElements, a display list, flat
 * shading with lighting, polygon stipple, polygon offset, two-sided lighting. */
struct clip_path_rule {
    bool arrays, arrays_clipped, elements, list, flat_lit, stipple, offset, two_side;
};

/** GL leaves the triangulation of quadrilaterals to the implementation, and the order of the
 * two triangles shows wherever they overlap (a concave quad of a strip).  Mesa 22.3:
 *   quads: does the host split them along 0-2, (0,1,2) (0,2,3), rather than the draw
 *     module's (0,1,3) (1,2,3)?  llvmpipe does for glBegin and glDrawArrays unless some vertex
 *     of the draw needs clipping, the draw is flat-shaded and lit, or polygon stipple is on;
 *     softpipe never does.
 *   strip: is quad i of a quad strip drawn (i, i+1, i+3) then (i+2, i, i+3), rather than the
 *     draw pipeline's other order (i+2, i, i+3) then (i, i+1, i+3)?  Both drivers do, except
 *     when the draw needs clipping or is stippled (and on softpipe, with polygon offset or
 *     two-sided lighting): those go through the draw module's pipeline stages. */
struct clip_quad_rule {
    bool known;                   /* the probe ran (else: the draw module's choices everywhere) */
    struct clip_path_rule quads, strip;
};

/** Render a few quads into an 8x8 framebuffer object and read the split back; the context
 * must be current and in its initial state (attach time).  The state is put back. */
void clip_probe_quads(struct cs_context *c, struct clip_quad_rule *r);
