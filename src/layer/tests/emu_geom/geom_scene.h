/* SPDX-License-Identifier: MIT */
/** \file geom_scene.h — the geometry tests' scenes: one per source of geometry. */
#pragma once

#include "geom_test.h"

/* Each draws into the current context (already set up by geom_scene_setup). */
void scene_immediate(void);
void scene_rect(void);
void scene_arrays(bool vbo);
void scene_eval(void);
void scene_lists(void);
void scene_lists_toggle(void);
void scene_lists_cube_toggle(void);

/** --no-lists: scenes leave their display-list parts out (the trace of what reaches the host
 * compares calls one for one; lists are the layer's own, with host lists of its making). */
extern bool geom_no_lists;

/* Immediate-mode helpers shared by the scenes. */
void sphere_immediate(float radius, int nu, int nv);
/** Unit-sphere point, normal, and parameters of grid point (i, j) of nu × nv. */
void sphere_point(int i, int j, int nu, int nv, float p[3], float uv[2]);
/** A row of 9 quads whose vertices are generic attribute zero, every glVertexAttrib form from
 * `first` on, generic attribute 1 set beside them, in quad k by form first + k (0.25 × the corner),
 * and with `trailing` last set to (0.5, 0.25, 0.125, 2) in a glBegin/glEnd of no vertex
 * (GL 2.0 contexts only). */
void generic_row(int first, bool trailing);
/** Generic attribute 1 is current with this value (GL 2.0 contexts only). */
void generic_check(float x, float y, float z, float w);
/** The GL version as major*10 + minor. */
int gl_version(void);
