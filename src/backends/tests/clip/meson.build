# SPDX-License-Identifier: MIT
# src/backends/tests/clip: the clip backend's splitter (pure) and its renders through the layer.

clip_test_inc = include_directories('..' / '..', '..' / '..' / '..' / 'layer')

test_clip_split = executable('test_clip_split', 'test_clip_split.c', clip_pure_sources,
  include_directories : clip_test_inc,
  dependencies : [core_dep], c_args : core_c_args)
test('clip_split', test_clip_split, args : ['20000'], suite : 'clip', timeout : 120)

# The scenes, drawn with plain EXT_texture_cube_map calls (run raw, or under build/cubeshim).
clip_image_lib = static_library('clip_image', 'clip_image.cpp', dependencies : [oiio_dep])
clip_render = executable('clip-render', 'clip_render.c', link_with : clip_image_lib,
  include_directories : [inc_public], dependencies : [osmesa_dep, m_dep])

# Where llvmpipe's rasterizer threads run while a large draw is built (stand-in threads).
test_clip_sched = executable('test_clip_sched', 'test_clip_sched.c', files('../../clip_sched.c'),
  include_directories : clip_test_inc, dependencies : [dependency('threads')], c_args : ['-D_GNU_SOURCE'])
test('clip_sched', test_clip_sched, suite : 'clip', timeout : 30)

# Through the whole layer: clip-render raw and under build/cubeshim --backend clip, in one test
# per group.  Only when the emulation front end is in the tree (clip needs it).
if clip_have_front
  test_clip_render = executable('test_clip_render', 'test_clip_render.c',
    link_with : clip_image_lib)
  clip_launcher = meson.project_build_root() / 'cubeshim'
  foreach group : ['faces', 'sphere', 'prims', 'units', 'light', 'eval', 'source', 'cache']
    test('clip_render_' + group, test_clip_render,
      args : [clip_launcher, clip_render.full_path(), group],
      depends : [cubeshim_lib, clip_render], suite : 'clip', timeout : 300)
  endforeach
endif

# The builder without GL: decompositions, winding, edge flags, flat colours (emu.h's types).
test_clip_build = executable('test_clip_build', 'test_clip_build.c',
  files('../../clip_build.c', '../../clip_split.c'), gl_generated_headers,
  include_directories : [clip_test_inc, include_directories('..' / '..' / '..' / '..' / 'include')],
  dependencies : [core_dep], c_args : core_c_args)
test('clip_build', test_clip_build, suite : 'clip', timeout : 60)
