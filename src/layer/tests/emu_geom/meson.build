# SPDX-License-Identifier: MIT
# Tests of the emulation front end's geometry half (src/layer/emu_geom*.c, emu_lists.c,
# emu_emit.c, emu_bezier.c).
#
# libcubeshim_geomtest.so is the layer's base + the geometry half + geomtest_stub.c, a stand-in
# for the plan and a backend that re-emits what was captured: every scene must then come out
# identical to the raw host's.  The same scenes with cube maps go through the real library and
# the clip backend once it is built in (they skip until then).

geomtest_lib = shared_library('cubeshim_geomtest',
  layer_base_sources, emu_geom_sources,
  files('../../../backends/native.c', 'geomtest_stub.c'),
  gl_generated[1], gl_generated[3], gl_generated_headers,
  include_directories : [inc_public, include_directories('../..', '../../../backends')],
  dependencies : [core_dep, dl_dep, threads_dep, m_dep],
  build_by_default : true)

geom_helpers = files('geom_test.c', 'geom_image.cpp')

geom_scene = executable('geom_scene',
  'geom_scene.c', 'geom_scene_arrays.c', 'geom_scene_eval.c', 'geom_scene_lists.c', geom_helpers,
  dependencies : [osmesa_dep, oiio_dep, m_dep])
geom_errors = executable('geom_errors', 'geom_errors.c', geom_helpers,
  dependencies : [osmesa_dep, oiio_dep, m_dep])
geom_imgdiff = executable('geom_imgdiff', 'geom_imgdiff.cpp', dependencies : [oiio_dep])

test('emu_bezier', executable('emu_bezier_test', 'emu_bezier_test.c',
                              files('../../emu_bezier.c'),
                              include_directories : include_directories('../..'),
                              dependencies : [m_dep]),
     suite : 'emu_geom')

geom_eval_current = executable('geom_eval_current', 'geom_eval_current.c', geom_helpers,
  dependencies : [osmesa_dep, oiio_dep, m_dep])
# GL 2.1, 5.1: "the evaluated values do not update the current values".  Mesa 22.3 scrambles
# them (a finding: the raw run is expected to fail); the layer's CPU evaluators must not.
test('emu_geom mesa finding: evaluators change current values', geom_eval_current,
     should_fail : true, suite : ['emu_geom', 'mesa-findings'])
test('emu_geom evaluators keep current values', geom_eval_current, suite : 'emu_geom',
     env : ['LD_PRELOAD=' + geomtest_lib.full_path(), 'CUBESHIM_BACKEND=geomtest'],
     depends : [geomtest_lib])

geom_list_current = executable('geom_list_current', 'geom_list_current.c', geom_helpers,
  dependencies : [osmesa_dep, oiio_dep, m_dep])
# GL 2.1, 5.4 and 2.7: a list's glBegin/glEnd of attributes only leaves them current.  Mesa
# 22.3 leaves uninitialised values (a finding: the raw run is expected to fail).
test('emu_geom mesa finding: a list of attributes only leaves garbage current', geom_list_current,
     should_fail : true, suite : ['emu_geom', 'mesa-findings'])
test('emu_geom a list of attributes only leaves them current', geom_list_current,
     suite : 'emu_geom',
     env : ['LD_PRELOAD=' + geomtest_lib.full_path(), 'CUBESHIM_BACKEND=geomtest'],
     depends : [geomtest_lib])

test('emu_geom errors', geom_errors, suite : 'emu_geom',
     env : ['LD_PRELOAD=' + geomtest_lib.full_path(), 'CUBESHIM_BACKEND=geomtest'],
     depends : [geomtest_lib])

geom_runner = files('run_geom.py')
geom_workdir = meson.current_build_dir() / 'out'
# name, source, extra runner arguments
geom_cases = [
  ['immediate', 'immediate', []],
  # Attributes the primitive does not carry stay constant on the host, where its own immediate
  # mode interpolates them per vertex: a colour exactly between two levels may round either way.
  ['immediate attrs only', 'immediate', ['--emit', 'attrs', '--tolerance', '1']],
  ['immediate emitted as glBegin', 'immediate', ['--emit', 'immediate']],
  ['immediate plan never', 'immediate', ['--plan', 'never', '--min-draws', '0', '--max-draws', '0']],
  ['rect', 'rect', []],
  ['arrays', 'arrays', []],
  ['arrays attrs only', 'arrays', ['--emit', 'attrs']],
  ['vbo', 'vbo', []],
  # Evaluated in double here, in float by the host: a few pixels differ by a few levels.
  ['eval', 'eval', ['--tolerance', '8', '--max-pixels', '16']],
  ['lists', 'lists', []],
  ['lists attrs only', 'lists', ['--emit', 'attrs']],
  ['lists plan never', 'lists', ['--plan', 'never', '--min-draws', '0', '--max-draws', '0']],
  ['lists shared', 'shared', []],
  ['lists toggled plan', 'toggle', ['--plan', 'q7']],
]
foreach c : geom_cases
  test('emu_geom ' + c[0], py,
       args : [geom_runner, '--scene', geom_scene, '--imgdiff', geom_imgdiff,
               '--lib', geomtest_lib.full_path(), '--source', c[1], '--workdir', geom_workdir] + c[2],
       depends : [geomtest_lib, geom_scene, geom_imgdiff],
       suite : 'emu_geom', timeout : 120)
endforeach

# The same sources, cube mapped (unit 0: REFLECTION_MAP or NORMAL_MAP texgen), raw against the
# real library under `build/cubeshim --backend clip`.  clip is exact except where a pixel's
# direction lies on a face boundary (each face filtered on its own, as the EXT spec allows) and
# where the host's float operations land a sample on the other side of a texel boundary, so a
# few pixels per image may differ: at most 1.5% of the image by more than 2/255.  A capture that
# lost or moved vertices changes whole primitives.
if clip_have_front
  clip_cases = [
    ['immediate', 'immediate', 'reflect'],
    ['immediate normal map', 'immediate', 'normal'],
    ['rect', 'rect', 'reflect'],
    ['arrays', 'arrays', 'reflect'],
    ['vbo', 'vbo', 'normal'],
    ['eval', 'eval', 'reflect'],
    ['lists', 'lists', 'reflect'],
    ['lists shared', 'shared', 'reflect'],
    ['lists compiled off, called on', 'cubelists', 'reflect'],
  ]
  test('emu_geom clip a list of attributes only leaves them current', geom_list_current,
       args : ['--cube'],
       env : ['LD_PRELOAD=' + cubeshim_lib.full_path(), 'CUBESHIM_BACKEND=clip'],
       depends : [cubeshim_lib], suite : 'emu_geom')
  test('emu_geom clip evaluators keep current values', geom_eval_current, args : ['--cube'],
       env : ['LD_PRELOAD=' + cubeshim_lib.full_path(), 'CUBESHIM_BACKEND=clip'],
       depends : [cubeshim_lib], suite : 'emu_geom')
  foreach c : clip_cases
    test('emu_geom clip ' + c[0], py,
         args : [geom_runner, '--scene', geom_scene, '--imgdiff', geom_imgdiff,
                 '--lib', cubeshim_lib.full_path(), '--launcher', meson.project_build_root() / 'cubeshim',
                 '--backend', 'clip', '--source', c[1], '--workdir', geom_workdir,
                 '--scene-arg=--cube', '--scene-arg=' + c[2],
                 '--tolerance', '2', '--max-pixels', '384', '--min-covered', '0.05'],
         depends : [cubeshim_lib, geom_scene, geom_imgdiff],
         suite : 'emu_geom', timeout : 180)
  endforeach
endif

# Not a test: the geometry half's cost per frame, for callgrind ratios (see geom_bench.c).
geom_bench = executable('geom_bench', 'geom_bench.c', geom_helpers,
  dependencies : [osmesa_dep, oiio_dep, m_dep])

# What reaches the host, traced by apitrace (the EGL build of the scenes): with no emulation
# needed, exactly the program's own calls; with clip and cube maps, no cube-map enumerant.
geom_apitrace = find_program('apitrace', required : false)
geom_egltrace = '/usr/lib/x86_64-linux-gnu/apitrace/wrappers/egltrace.so'
geom_opengl = dependency('opengl', required : false)
if geom_apitrace.found() and fs.exists(geom_egltrace)
  geom_scene_egl = executable('geom_scene_egl',
    'geom_scene.c', 'geom_scene_arrays.c', 'geom_scene_eval.c', 'geom_scene_lists.c', geom_helpers,
    c_args : ['-DGEOM_EGL'],
    dependencies : [egl_dep, geom_opengl.found() ? geom_opengl : gl_dep, oiio_dep, m_dep])
  geom_trace = files('run_trace.py')
  # (Not 'arrays': apitrace 11 crashes tracing its client arrays, raw as well.)
  foreach s : ['immediate', 'rect', 'vbo', 'eval']
    test('emu_geom trace same calls ' + s, py,
         args : [geom_trace, 'same-calls', '--scene', geom_scene_egl, '--apitrace', geom_apitrace.full_path(),
                 '--egltrace', geom_egltrace, '--lib', geomtest_lib.full_path(), '--source', s],
         depends : [geomtest_lib, geom_scene_egl], suite : 'emu_geom', timeout : 180)
  endforeach
  if clip_have_front
    foreach s : ['immediate', 'rect', 'vbo', 'eval', 'lists', 'cubelists']
      test('emu_geom trace no cube enum ' + s, py,
           args : [geom_trace, 'no-cube', '--scene', geom_scene_egl, '--apitrace', geom_apitrace.full_path(),
                   '--egltrace', geom_egltrace, '--lib', cubeshim_lib.full_path(), '--source', s],
           depends : [cubeshim_lib, geom_scene_egl], suite : 'emu_geom', timeout : 180)
    endforeach
  endif
endif
