/* SPDX-License-Identifier: MIT */
/** \file test_clip_render.c — clip against the raw host in one run: the same scene drawn by clip-render raw and under `cubeshim --backend clip`, compared pixel by pixel.
 *
 * EXT_texture_cube_map, 3.8.10: "the interpolated per-fragment (s,t,r) selects one of the cube
 * map face's 2D image based on the largest magnitude coordinate direction ... s = ( sc/|ma| +
 * 1 ) / 2, t = ( tc/|ma| + 1 ) / 2".  The clip backend draws each piece with one face's 2D
 * image and projective coordinates, so wherever both pick the same face the images must agree
 * within the case's stated tolerance.  Per case, three pairs of renders:
 *   - the scene with patterned faces (the comparison: max channel difference <= tol, in 1/255);
 *   - one solid colour per face, NEAREST (which face each pixel samples: pixels where raw and
 *     clip sample different faces must lie on a seam of the raw image — a pixel whose 3x3
 *     neighbourhood shows two faces — and are exempt from the first comparison: there each face
 *     is filtered on its own, as the EXT spec allows);
 *   - every texel white, lighting off (the coverage: bit-identical, 0 differing pixels — the
 *     pieces cover exactly what the primitive covers, no crack, no overlap at a face boundary).
 *
 *   test_clip_render LAUNCHER CLIP_RENDER GROUP
 */
#include "clip_image.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

struct tcase {
    const char *group, *name;
    const char *args;             /* clip-render options */
    int tol;                      /* max channel difference off the seams, in 1/255 */
    int max_off;                  /* pixels allowed above tol off the seams (texel-boundary rounding) */
    const char *ref;              /* "raw" (default) or a backend name: the reference */
    int max_cover;                /* coverage pixels allowed to differ (0 but for split lines) */
    bool faces_exact;             /* every pixel samples the host's face, seams too (no exact
                                   * tie in the scene: bend_boundaries, clip_build.c) */
};

/* The cases.  tol 0 with NEAREST means the same texel; LINEAR's 1/255 is the host's own
 * rounding of the blend.  max_off: NEAREST samples the host computes as s'/q' where it would
 * compute sc/|ma| — the same value, not the same float operations — so a sample within rounding
 * of a texel boundary may land one texel over (measured: 2 of 65536 pixels on the reflection
 * sphere, 0 elsewhere); those are allowed, at most 8 per image. */
static const struct tcase cases[] = {
    { "faces", "faces_nearest", "--scene faces --filter nearest", 0, 0, NULL, 0, true },
    { "faces", "faces_linear", "--scene faces --filter linear", 1, 0, NULL, 0, true },
    { "sphere", "sphere_reflect_nearest", "--scene sphere --texgen reflect --filter nearest", 0, 8, NULL, 0, true },
    { "sphere", "sphere_reflect_linear", "--scene sphere --texgen reflect --filter linear", 1, 0, NULL, 0, true },
    { "sphere", "sphere_normal_nearest", "--scene sphere --texgen normal --filter nearest", 0, 8, NULL, 0, false },
    { "sphere", "sphere_normal_linear", "--scene sphere --texgen normal --filter linear", 1, 0, NULL, 0, false },
    { "sphere", "sphere_explicit", "--scene sphere --texgen explicit --filter linear", 1, 0, NULL, 0, true },
    { "sphere", "sphere_arrays", "--scene sphere --path arrays --filter linear", 1, 0, NULL, 0, true },
    /* The benchmark's sphere (scripts/bench-clip), turned: a frame's face boundaries pass
     * within 0.001 px of a pixel centre here and there, and the pieces' edges, whose ends lie
     * on the host's grid, must still leave every centre on its face's side (measured before
     * bend_boundaries: 1-2 pixels of another face per frame, at the seams).  Normal-map
     * spheres are not exact: seen head-on their boundaries run through pixel centres exactly,
     * where the host's float interpolation picks the face (9 pixels of sphere_normal_*). */
    { "sphere", "sphere_turned_3", "--scene sphere --tess 64 --size 512x512 --texgen reflect --filter linear --spin --frames 3", 1, 0, NULL, 0, true },
    { "sphere", "sphere_turned_arrays_12", "--scene sphere --tess 64 --size 512x512 --texgen reflect --filter linear --path arrays --spin --frames 12", 1, 0, NULL, 0, true },
    { "sphere", "sphere_turned_25", "--scene sphere --tess 64 --size 512x512 --texgen reflect --filter nearest --spin --frames 25", 0, 8, NULL, 0, true },
    /* GL_QUADS from a display list or glDrawElements: llvmpipe splits them along 1-3, from
     * glBegin or glDrawArrays along 0-2; clip follows where the front end says a draw came
     * from (cs_emu_prims.source, emu.h). */
    { "source", "quads_display_list", "--scene sphere --path list --filter linear", 1, 0, NULL, 0, true },
    { "source", "quads_elements_list_flat", "--scene sphere --tess 8 --path list --shade flat --filter linear", 1, 4, NULL, 0, true },
    { "prims", "every_mode_arrays", "--scene prims --path arrays --filter linear", 1, 0, NULL, 0, true },
    { "prims", "every_mode_list", "--scene prims --path list --filter linear", 1, 0, NULL, 0, true },
    /* Polygon modes draw edges and vertices, with edge flags: the split keeps the primitive's
     * boundary edges (flag as given) and its vertices, nothing of its own.  (On the prims
     * scene's grid some edges lie exactly in a boundary plane; a LINE-mode edge there samples the
     * face of the piece beside it, where the host breaks the tie: not done, see the report.) */
    /* A line split at a face boundary is two lines meeting at the split point, which the host
     * rasterizes with its own end rule: a pixel or two there may be drawn differently, and a
     * pixel of another face may show (measured: 4 pixels, 3 of them off the detected seams). */
    { "prims", "polygon_mode_line", "--scene sphere --polymode line --filter linear", 1, 0, NULL, 8, false },
    { "prims", "polygon_mode_point", "--scene prims --polymode point --filter linear", 1, 0, NULL, 0, true },
    { "prims", "polygon_mode_point_sphere", "--scene sphere --polymode point --filter linear", 1, 0, NULL, 0, true },
    { "prims", "quadstrip", "--scene sphere --prim quadstrip --filter linear", 1, 0, NULL, 0, true },
    { "prims", "tristrip", "--scene sphere --prim tristrip --filter linear", 1, 0, NULL, 0, true },
    { "prims", "triangles", "--scene sphere --prim tris --filter linear", 1, 0, NULL, 0, true },
    { "prims", "polygons", "--scene sphere --prim polygon --filter linear", 1, 0, NULL, 0, true },
    { "prims", "fans", "--scene sphere --prim fan --filter linear", 1, 0, NULL, 0, true },
    { "prims", "grid_texcoord3", "--scene grid --tess 24 --filter linear", 1, 0, NULL, 0, true },
    { "prims", "every_mode", "--scene prims --filter linear", 1, 0, NULL, 0, true },
    { "prims", "every_mode_flat", "--scene prims --filter linear --shade flat", 1, 0, NULL, 0, true },
    { "prims", "lines_points", "--scene lines --filter linear", 1, 0, NULL, 0, false },
    /* No depth test, blending: the primitives' order shows, and clip keeps it.  Two layers
     * blended, each within 1/255: 2/255. */
    { "units", "order_kept_blended", "--scene sphere --blend --filter linear", 2, 0, NULL, 0, true },
    { "units", "order_kept_blended_prims", "--scene prims --blend --filter linear", 1, 0, NULL, 0, true },
    { "units", "two_cube_units", "--scene sphere --unit1 cube --filter linear", 1, 0, NULL, 0, false },
    { "units", "two_cube_units_explicit", "--scene prims --unit1 cube --filter linear", 1, 0, NULL, 0, false },
    { "units", "beside_2d", "--scene sphere --unit1 2d --filter linear", 1, 0, NULL, 0, true },
    { "units", "beside_objlinear", "--scene sphere --unit1 objlinear --filter linear", 1, 0, NULL, 0, true },
    { "units", "beside_spheremap", "--scene sphere --unit1 spheremap --filter linear", 1, 0, NULL, 0, true },
    { "units", "texture_matrix", "--scene sphere --texmatrix rot --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_sphere_64", "--scene sphere --tess 64 --light on,spec --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_sphere_8", "--scene sphere --tess 8 --light on,spec --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_separate_specular", "--scene sphere --tess 8 --light on,sep --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_local_positional", "--scene sphere --tess 8 --light on,spec,local,pos --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_spot", "--scene sphere --tess 8 --light on,spot --filter linear", 1, 0, NULL, 0, true },
    /* Two-sided: the host's culling picks each piece's side; a piece of a triangle seen almost
     * edge-on can come out of the other sign than the whole (its area is rounding): a pixel
     * or two on the silhouette (measured: 0 on llvmpipe, 1 on softpipe). */
    { "light", "lit_two_sided", "--scene cup --tess 8 --light on,spec,two --filter linear", 1, 2, NULL, 0, true },
    { "light", "lit_color_material", "--scene sphere --tess 8 --light on,cm,spec --filter linear", 1, 0, NULL, 0, true },
    { "light", "lit_normalize", "--scene sphere --tess 8 --light on,spec,normalize --filter linear", 1, 0, NULL, 0, false },
    /* Flat shading makes colour jump across edges, so the owner of a pixel centred within
     * rounding of a split edge shows: the host rasterizes the split edge p-m-q with m snapped to
     * its subpixel grid, not the straight p-q (measured: at most 1 pixel per image). */
    { "light", "lit_flat", "--scene sphere --tess 8 --light on,spec --shade flat --filter linear", 1, 4, NULL, 0, true },
    { "light", "lit_flat_quads_inside", "--scene sphere --tess 8 --light on --shade flat --filter linear", 1, 4, NULL, 0, true },
    /* Evaluators: the front end evaluates the meshes and draws them as Mesa's own
     * glEvalMesh2 does (its triangulation), so clip's pieces interpolate as the host's would. */
    { "eval", "teapot", "--scene teapot --tess 8 --filter linear", 1, 0, NULL, 0, true },
    { "eval", "lit_teapot", "--scene teapot --tess 8 --light on,spec --filter linear", 1, 0, NULL, 0, true },
    /* The third of three identical frames: drawn from the runs kept for identical draws
     * (clip_cache.h) — the same images. */
    { "cache", "cached_sphere", "--scene sphere --filter nearest --frames 3", 0, 8, NULL, 0, true },
    { "cache", "cached_lit_cup_two_sided", "--scene cup --tess 8 --light on,spec,two --filter linear --frames 3", 1, 0, NULL, 0, true },
    { "cache", "cached_prims_flat", "--scene prims --shade flat --filter linear --frames 3", 1, 0, NULL, 0, true },
    { "cache", "cached_teapot", "--scene teapot --tess 8 --filter linear --frames 3", 1, 0, NULL, 0, true },
    { "cache", "cached_display_list", "--scene sphere --path list --unit1 spheremap --filter linear --frames 3", 1, 0, NULL, 0, true },
    { "units", "texture_matrix_negative_q", "--scene sphere --texmatrix negq --filter linear", 1, 0,
      "native", 0, true },
};

static const char *launcher, *render;

/* Run clip-render with `args` plus extra, raw (backend NULL) or under the launcher. */
static bool run(const char *backend, const char *args, const char *extra, const char *out)
{
    char cmd[8192];
    if (backend)
        snprintf(cmd, sizeof cmd, "sh '%s' --backend %s '%s' %s %s --out '%s' >/dev/null", launcher,
                 backend, render, args, extra, out);
    else
        snprintf(cmd, sizeof cmd, "'%s' %s %s --out '%s' >/dev/null", render, args, extra, out);
    int st = system(cmd);
    if (st != 0) {
        fprintf(stderr, "FAIL: exit status %d: %s\n", WIFEXITED(st) ? WEXITSTATUS(st) : -1, cmd);
        return false;
    }
    return true;
}

struct img {
    int w, h;
    unsigned char *p;
};

static bool load(const char *path, struct img *im)
{
    return clip_image_read(path, &im->w, &im->h, &im->p) == 0;
}

/* Which face's solid colour (clip-render --tex faces) a pixel shows, -1 for the background. */
static int face_of(const unsigned char *px)
{
    static const unsigned char solid[6][3] = {
        { 230, 40, 40 }, { 40, 200, 60 }, { 50, 60, 230 },
        { 230, 220, 40 }, { 40, 220, 220 }, { 220, 50, 220 },
    };
    int best = -1, bd = 60;
    for (int f = 0; f < 6; f++) {
        int d = abs(px[0] - solid[f][0]) + abs(px[1] - solid[f][1]) + abs(px[2] - solid[f][2]);
        if (d < bd)
            bd = d, best = f;
    }
    return best;
}

static bool seam_at(const struct img *faces, int x, int y)
{
    int f = face_of(faces->p + 4 * (y * faces->w + x));
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= faces->w || yy >= faces->h)
                continue;
            int g = face_of(faces->p + 4 * (yy * faces->w + xx));
            if (g >= 0 && f >= 0 && g != f)
                return true;
        }
    return false;
}

/* Chebyshev distance from (x, y) to the nearest pixel of another face (up to 9: none near). */
static int seam_distance(const struct img *faces, int x, int y)
{
    int f = face_of(faces->p + 4 * (y * faces->w + x));
    for (int r = 1; r < 9; r++)
        for (int dy = -r; dy <= r; dy++)
            for (int dx = -r; dx <= r; dx++) {
                int xx = x + dx, yy = y + dy;
                if (xx < 0 || yy < 0 || xx >= faces->w || yy >= faces->h)
                    continue;
                int g = face_of(faces->p + 4 * (yy * faces->w + xx));
                if (g >= 0 && f >= 0 && g != f)
                    return r;
            }
    return 9;
}

/* Face maps to take seams from: unit 0's, and unit 1's when it is a cube map too, or for
 * blended scenes (every layer shows) unit 0's of the farthest layer. */
static int face_maps(const struct tcase *t)
{
    return strstr(t->args, "--unit1 cube") || strstr(t->args, "--blend") ? 2 : 1;
}

struct renders {
    struct img pat[2], faces[2][2], white[2];    /* [ref, clip] */
};

/* One process per side renders the scene, its face maps and its coverage. */
static bool render_all(const struct tcase *t, const char *dir, struct renders *r)
{
    const char *ref = t->ref && strcmp(t->ref, "raw") ? t->ref : NULL;
    const char *who[2] = { ref, "clip" };
    for (int k = 0; k < 2; k++) {
        char pat[1024], f0[1024], f1[1024], wh[1024], extra[4200];
        const char *side = k ? "clip" : "ref";
        snprintf(pat, sizeof pat, "%s/%s_%s.png", dir, t->name, side);
        snprintf(f0, sizeof f0, "%s/%s_faces0_%s.png", dir, t->name, side);
        snprintf(f1, sizeof f1, "%s/%s_faces1_%s.png", dir, t->name, side);
        snprintf(wh, sizeof wh, "%s/%s_white_%s.png", dir, t->name, side);
        bool blend = strstr(t->args, "--blend") != NULL;
        snprintf(extra, sizeof extra, "--out-faces0 '%s' --out-white '%s' %s '%s'", f0, wh,
                 face_maps(t) < 2 ? "--out-white" : blend ? "--out-far" : "--out-faces1",
                 face_maps(t) < 2 ? wh : f1);
        if (!run(who[k], t->args, extra, pat) || !load(pat, &r->pat[k]) ||
            !load(f0, &r->faces[0][k]) || !load(wh, &r->white[k]) ||
            (face_maps(t) > 1 && !load(f1, &r->faces[1][k])))
            return false;
    }
    return true;
}

static bool check_case(const struct tcase *t, const char *dir)
{
    struct renders r;
    memset(&r, 0, sizeof r);
    if (!render_all(t, dir, &r))
        return false;
    int w = r.pat[0].w, h = r.pat[0].h, n = w * h;
    bool *exempt = calloc((size_t)n, 1);
    int mismatch = 0, off_seam = 0, above = 0, maxd = 0, coverage = 0, seams = 0;
    for (int u = 0; u < face_maps(t); u++)
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                bool s = seam_at(&r.faces[u][0], x, y);
                seams += s;
                if (face_of(r.faces[u][0].p + 4 * i) == face_of(r.faces[u][1].p + 4 * i))
                    continue;
                mismatch++;
                exempt[i] = true;
                off_seam += !s && !seam_at(&r.faces[u][1], x, y);
            }
    for (int i = 0; i < n; i++) {
        int d = 0;
        for (int k = 0; k < 4; k++) {
            int e = abs(r.pat[0].p[4 * i + k] - r.pat[1].p[4 * i + k]);
            d = e > d ? e : d;
        }
        if (!exempt[i]) {
            maxd = d > maxd ? d : maxd;
            if (d > t->tol && above++ < 4) {
                const unsigned char *a = r.pat[0].p + 4 * i, *b = r.pat[1].p + 4 * i;
                printf("     (%d, %d): ref %d %d %d, clip %d %d %d, %d px from a seam\n", i % w,
                       i / w, a[0], a[1], a[2], b[0], b[1], b[2],
                       seam_distance(&r.faces[0][0], i % w, i / w));
            }
        }
        coverage += memcmp(r.white[0].p + 4 * i, r.white[1].p + 4 * i, 4) != 0;
    }
    bool ok = above <= t->max_off && off_seam <= t->max_cover && coverage <= t->max_cover &&
              (!t->faces_exact || mismatch == 0);
    printf("%s %s: off the seams max %d/255 (tol %d), %d px above tol (allowed %d); "
           "faces differ at %d px (%d off a seam; %d seam px; allowed %s); coverage differs "
           "at %d px (allowed %d)\n",
           ok ? "ok  " : "FAIL", t->name, maxd, t->tol, above, t->max_off, mismatch, off_seam,
           seams, t->faces_exact ? "0" : "at seams", coverage, t->max_cover);
    free(exempt);
    for (int k = 0; k < 2; k++) {
        free(r.pat[k].p);
        free(r.white[k].p);
        free(r.faces[0][k].p);
        free(r.faces[1][k].p);
    }
    return ok;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: test_clip_render LAUNCHER CLIP_RENDER GROUP\n");
        return 2;
    }
    launcher = argv[1];
    render = argv[2];
    char dir[] = "/tmp/clip-render-XXXXXX";
    if (!mkdtemp(dir)) {
        fprintf(stderr, "cubeshim: error: mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    unsetenv("CUBESHIM_BACKEND");
    unsetenv("LD_PRELOAD");
    int failed = 0, ran = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        if (strcmp(cases[i].group, argv[3]) != 0)
            continue;
        ran++;
        failed += !check_case(&cases[i], dir);
    }
    if (!ran) {
        fprintf(stderr, "cubeshim: error: no case in group %s\n", argv[3]);
        return 2;
    }
    if (failed)
        printf("%d of %d cases failed; images kept in %s\n", failed, ran, dir);
    else {
        char cmd[256];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0)
            fprintf(stderr, "note: could not remove %s\n", dir);
    }
    return failed ? 1 : 0;
}
