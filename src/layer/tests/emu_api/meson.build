# SPDX-License-Identifier: MIT
# src/layer/tests/emu_api: the emulation's API half (issue 4 parts 2 and 5, plan and host set-up).
#
# libcubeshim-emutest.so is the shipped library's layer with a test-only emulating backend
# (`emu-test`, emu_test_backend.c) in place of src/backends/backends.c, plus test hooks: it
# tests the front end without depending on any real emulating backend.  When the real `clip`
# backend is registered in libcubeshim.so, the transcript test also runs through it.

emutest_lib = shared_library('cubeshim-emutest',
  layer_sources, files('../../../backends/native.c', 'emu_test_backend.c'),
  gl_generated[1], gl_generated[3], gl_generated_headers,
  include_directories : [inc_public, include_directories('../..', '../../../backends')],
  dependencies : [core_dep, dl_dep, threads_dep, m_dep])

emu_api_inc = include_directories('../..')

emu_api_diff = executable('emu_api_diff', 'emu_api_diff.c',
  dependencies : [osmesa_dep, glu_dep])
opengl_dep = dependency('opengl', required : false)
emu_api_diff_egl = executable('emu_api_diff_egl', 'emu_api_diff.c', c_args : ['-DEMU_API_EGL'],
  dependencies : [egl_dep, opengl_dep.found() ? opengl_dep : gl_dep, glu_dep])

emu_api_plan = executable('emu_api_plan', 'emu_api_plan.c', gl_generated_headers,
  include_directories : [inc_public, emu_api_inc, include_directories('../../../core')],
  dependencies : [osmesa_dep, dl_dep, m_dep])

run_diff = find_program('run_diff.sh')
env = ['EMUTEST_LIB=' + emutest_lib.full_path(), 'CUBESHIM_LIB=' + cubeshim_lib.full_path()]

test('emu_api_transcript', run_diff, args : [emu_api_diff.full_path()],
  depends : [emutest_lib, cubeshim_lib, emu_api_diff], env : env, suite : 'emu_api', timeout : 120)
test('emu_api_plan', emu_api_plan,
  env : env + ['LD_PRELOAD=' + emutest_lib.full_path(), 'CUBESHIM_BACKEND=emu-test'],
  depends : [emutest_lib], suite : 'emu_api', timeout : 60)

apitrace = find_program('apitrace', required : false)
egltrace = '/usr/lib/x86_64-linux-gnu/apitrace/wrappers/egltrace.so'
if apitrace.found() and fs.exists(egltrace)
  test('emu_api_no_cube_enum_to_host', find_program('run_trace.sh'),
    args : [emu_api_diff_egl.full_path(), apitrace.full_path(), egltrace],
    depends : [emutest_lib, cubeshim_lib, emu_api_diff_egl], env : env, suite : 'emu_api',
    timeout : 180)
endif

# What is refused between glBegin and glEnd (the host's own Begin, and an emulated one), list
# names, compiled errors: the transcript of emu_api_begin.c through run_diff.sh.
emu_api_begin = executable('emu_api_begin', 'emu_api_begin.c', dependencies : [osmesa_dep])
test('emu_api_begin', run_diff, args : [emu_api_begin.full_path()],
  depends : [emutest_lib, cubeshim_lib, emu_api_begin], env : env, suite : 'emu_api', timeout : 60)
