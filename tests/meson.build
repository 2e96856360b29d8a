# SPDX-License-Identifier: MIT
# tests/: functional tests of the layer as a whole — header, install, integration (OSMesa, EGL,
# GLX under Xvfb, piglit), lazy contexts, bad input, the native backend's correction of Mesa,
# exports, and a sanitizer build.  Every test is registered from a table below.

cst_inc = include_directories('lib', '../include')
cst_lib = static_library('cst', 'lib/cstest.c', 'lib/glfn.c', 'lib/scene.c', 'lib/layercheck.c',
  'lib/ctx_egl.c',
  include_directories : cst_inc,
  c_args : ['-DGL_GLEXT_PROTOTYPES'],
  dependencies : [egl_dep.partial_dependency(compile_args : true, includes : true), dl_dep, m_dep])
# GL_GLEXT_PROTOTYPES before any header: osmesa.h and GLFW include <GL/gl.h> themselves.
cst_dep = declare_dependency(link_with : cst_lib, include_directories : cst_inc,
  compile_args : ['-DGL_GLEXT_PROTOTYPES'],
  dependencies : [dl_dep, m_dep])
# Link-time GL table; resolved against whichever GL library the program links.
cst_linked = files('lib/glfn_linked.c')
cst_egl_linked = files('lib/egl_linked.c')

# name : [sources, dependencies]
cst_progs = {
  'osmesa' : [files('progs/osmesa.c') + cst_linked, [osmesa_dep]],
  'egl-linked' : [files('progs/egl.c') + cst_linked + cst_egl_linked, [egl_dep, gl_dep]],
  'egl-dlopen' : [files('progs/egl.c'), [egl_dep.partial_dependency(compile_args : true, includes : true)]],
  'threads' : [files('progs/threads.c') + cst_linked + cst_egl_linked, [egl_dep, gl_dep, threads_dep]],
  'shared' : [files('progs/shared.c') + cst_linked + cst_egl_linked, [egl_dep, gl_dep]],
  'glfw' : [files('progs/glfw.c') + cst_linked, [glfw_dep, gl_dep]],
  'glut' : [files('progs/glut.c') + cst_linked, [glut_dep, gl_dep]],
  'native-fix' : [files('progs/native_fix.c') + cst_linked, [osmesa_dep]],
}
cst_prog_args = {'egl-dlopen' : ['-DCST_DLOPEN']}

cst_exe = {}
foreach name, spec : cst_progs
  cst_exe += {name : executable('cst-' + name, spec[0],
    c_args : cst_prog_args.get(name, []),
    dependencies : [cst_dep] + spec[1])}
endforeach

# The exports test's typed calls, generated from gl.xml and the layer's export list.
export_calls_c = custom_target('export_calls_generated',
  input : [exports_txt],
  output : 'export_calls_generated.c',
  command : [py, files('gen_export_calls.py'), '--xml', gl_xml, '--names', '@INPUT0@',
             '--out', '@OUTPUT@'],
  depend_files : [gl_xml])
cst_exe += {'exports' : executable('cst-exports', 'progs/exports.c', export_calls_c,
  include_directories : include_directories('progs'),
  dependencies : [cst_dep, osmesa_dep])}
cst_exe += {'exports-gpa' : executable('cst-exports-gpa', 'progs/exports.c', export_calls_c,
  c_args : ['-DCST_EXPORTS_GPA'],
  include_directories : include_directories('progs'),
  dependencies : [cst_dep, osmesa_dep, gl_dep, egl_dep])}

# A doctored host for the missing-function test: its eglGetProcAddress hides names.
cst_hide = shared_library('cst-hide', 'progs/hide.c', dependencies : [dl_dep,
  egl_dep.partial_dependency(compile_args : true, includes : true)])

# ---- integration, lazy-context, bad-input and native-backend tests -------------------------
# name : [suite, program, program args, driver args]
integration_py = files('drivers/integration.py')
cst_launcher = meson.project_build_root() / 'cubeshim'
cst_integration = {
  # (a) OSMesa-only program: linked symbols and OSMesaGetProcAddress.
  'osmesa-linked' : ['integration', 'osmesa', ['--lookup', 'linked'],
                     ['--log-before', 'marker: first GL call']],
  'osmesa-getprocaddress' : ['integration', 'osmesa', ['--lookup', 'gpa'], []],
  # (b) EGL surfaceless, desktop GL: linked, and dlopen()+dlsym() like waffle/GLFW/epoxy.
  'egl-linked' : ['integration', 'egl-linked', ['--lookup', 'linked'],
                  ['--log-before', 'marker: first GL call']],
  'egl-linked-getprocaddress' : ['integration', 'egl-linked', ['--lookup', 'gpa'], []],
  'egl-dlopen-dlsym' : ['integration', 'egl-dlopen', ['--lookup', 'dlsym'],
                        ['--log-before', 'marker: first GL call']],
  'egl-dlopen-getprocaddress' : ['integration', 'egl-dlopen', ['--lookup', 'gpa'], []],
  # (c) GLX windows under the test's own Xvfb: GLFW reaches glXMakeCurrent through dlsym on
  # its own libGL handle; freeglut calls glXMakeContextCurrent by symbol.
  'glfw-linked' : ['integration', 'glfw', ['--lookup', 'linked'], ['--xvfb']],
  'glfw-getprocaddress' : ['integration', 'glfw', ['--lookup', 'gpa'], ['--xvfb']],
  'glut' : ['integration', 'glut', [], ['--xvfb']],
  # (e) two threads with a context each; two contexts sharing objects.
  # softpipe: llvmpipe itself crashes now and then with two contexts in two threads (raw, no
  # layer; FINDINGS.md), which would make this test about Mesa instead of about the layer.
  'threads' : ['integration', 'threads', ['--iterations', '2000'],
               ['--contexts', '2', '--env', 'GALLIUM_DRIVER=softpipe']],
  'shared-contexts' : ['integration', 'shared', [], ['--contexts', '2']],
  # Context destruction is seen: a second context (often at the freed one's address) gets its
  # own log line and starts from the initial state, not from the destroyed context's.
  'recreate-osmesa' : ['integration', 'osmesa', ['--recreate'], ['--contexts', '2']],
  'recreate-egl-dlopen' : ['integration', 'egl-dlopen', ['--recreate', '--lookup', 'dlsym'],
                           ['--contexts', '2']],
  # Lazy context: MakeCurrent through libc's own dlsym; the layer finds the context at the
  # first intercepted call, and logs then.
  'lazy-osmesa' : ['lazy', 'osmesa', ['--hidden-makecurrent'], ['--log-after', 'marker: first GL call']],
  'lazy-egl-linked' : ['lazy', 'egl-linked', ['--hidden-makecurrent'], ['--log-after', 'marker: first GL call']],
  'lazy-egl-dlopen' : ['lazy', 'egl-dlopen', ['--hidden-makecurrent', '--lookup', 'dlsym'],
                       ['--log-after', 'marker: first GL call']],
  # Bad input.
  'bad-backend-name' : ['badinput', 'osmesa', [], ['--backend', 'no-such-backend',
                        '--expect-backend', 'native', '--errors', '1',
                        '--error-mentions', 'no-such-backend']],
  'no-context-osmesa' : ['badinput', 'osmesa', ['--call-before-context'], ['--max-errors', '1']],
  # A command the host lacks under every registry name (hidden by libcst-hide.so), reached
  # through the layer's export.
  'missing-host-function' : ['badinput', 'egl-dlopen', ['--lookup', 'gpa', '--call-missing'],
                             ['--preload-after', cst_hide.full_path(), '--env',
                              'CST_HIDE=glPrioritizeTextures,glPrioritizeTexturesEXT', '--errors', '1',
                              '--error-mentions', 'glPrioritizeTextures']],
  'no-context-egl-dlopen' : ['badinput', 'egl-dlopen', ['--call-before-context', '--lookup', 'dlsym'],
                             ['--max-errors', '1']],
  # The native backend corrects Mesa: an incomplete cube map does not fall back to 2D.
  'native-correction' : ['native', 'native-fix', [], ['--layer-only', '--launcher', cst_launcher]],
  'native-correction-preload' : ['native', 'native-fix', [], ['--layer-only']],
  'native-correction-recreate' : ['native', 'native-fix', ['--recreate'],
                                  ['--layer-only', '--contexts', '2']],
}
foreach name, t : cst_integration
  test(name, py,
    args : [integration_py, '--layer', cubeshim_lib, '--exports', exports_txt] + t[3]
           + ['--', cst_exe[t[1]]] + t[2],
    depends : [cubeshim_lib, cst_hide],
    suite : ['functional', t[0]],
    timeout : 120)
endforeach

# Raw Mesa against the same spec sentence: expected to fail (Mesa falls back to the enabled
# lower-priority target; see FINDINGS.md).  An unexpected pass means Mesa changed.
test('mesa-deviation-incomplete-cube', cst_exe['native-fix'],
  args : ['--raw', '--case', 'missing-face+2d'],
  should_fail : true, suite : ['functional', 'native', 'mesa-findings'])

# (d) piglit's own cube-map tests, raw and through the native backend.
piglit_dir = '/usr/lib/x86_64-linux-gnu/piglit/bin'
cst_piglit = {
  'piglit-cubemap' : ['cubemap', []],
  'piglit-cubemap-npot' : ['cubemap', ['npot']],
  'piglit-cubemap-mismatch' : ['cubemap-mismatch', []],
  'piglit-texgen' : ['texgen', []],
  'piglit-gl-1.0-texgen' : ['gl-1.0-texgen', []],
  'piglit-arb_texture_cube_map-unusual-order' : ['arb_texture_cube_map-unusual-order', []],
}
foreach name, p : cst_piglit
  bin = piglit_dir / p[0]
  if fs.exists(bin)
    test(name, py,
      args : [integration_py, '--layer', cubeshim_lib, '--piglit', '--contexts-at-least', '1',
              '--env', 'PIGLIT_PLATFORM=surfaceless_egl', '--', bin] + p[1]
             + ['-auto', '-fbo'],
      depends : [cubeshim_lib], suite : ['functional', 'piglit'], timeout : 120)
  endif
endforeach

# ---- exports -----------------------------------------------------------------------------
preload_env = {'LD_PRELOAD' : cubeshim_lib.full_path(), 'CUBESHIM_BACKEND' : 'native'}
cst_exports_tests = {
  'exports-symbols' : ['exports', ['symbols'], {}],
  'exports-calls-nocontext' : ['exports', ['calls-nocontext'], preload_env],
  'exports-calls-context' : ['exports', ['calls-context'], preload_env],
  'exports-getprocaddress' : ['exports-gpa', ['getprocaddress'], preload_env],
  'exports-dlsym-libGL' : ['exports-gpa', ['dlsym-handle', '@LIST@', 'libGL.so.1'], preload_env],
  'exports-dlsym-libOpenGL' : ['exports-gpa', ['dlsym-handle', '@LIST@', 'libOpenGL.so.0'], preload_env],
}
foreach name, t : cst_exports_tests
  argv = [t[1][0], cubeshim_lib, exports_txt] + (t[1].length() > 2 ? [t[1][2]] : [])
  test(name, cst_exe[t[0]], args : argv, env : t[2], depends : [cubeshim_lib],
    suite : ['functional', 'exports'], timeout : 120)
endforeach

# ---- the drop-in header ------------------------------------------------------------------
cxx = meson.get_compiler('cpp')
test('header-enums', py,
  args : [files('drivers/header_test.py'), '--cc', ' '.join(cc.cmd_array()),
          '--cxx', ' '.join(cxx.cmd_array()),
          '--include', meson.project_source_root() / 'include',
          '--old-gl', meson.current_source_dir() / 'old_gl',
          '--src', files('header/enums.c')],
  suite : ['functional', 'header'], timeout : 120)

# ---- meson install into a temporary prefix, used through pkg-config and the launcher -----
test('install', py,
  args : [files('drivers/install_test.py'), '--source', meson.project_source_root(),
          '--workdir', meson.current_build_dir() / 'install-work', '--cc', ' '.join(cc.cmd_array()),
          '--prog', files('install/oldprog.c')],
  suite : ['functional', 'install'], timeout : 300, is_parallel : false)

# ---- ASan + UBSan: a separate sanitized build of the layer and the integration programs --
test('asan-ubsan', py,
  args : [files('drivers/asan_test.py'), '--source', meson.project_source_root(),
          '--workdir', meson.current_build_dir() / 'asan-work'],
  suite : ['functional', 'slow'], timeout : 600, is_parallel : false)

# ---- the call-overhead benchmark's workload (run by scripts/bench-overhead; not a test) ---
executable('cst-bench-calls', 'bench/bench_calls.c', dependencies : [osmesa_dep],
  include_directories : include_directories('../include'))

# ---- a core-profile context: a real host without fixed-function cube mapping ------------------
cst_core = executable('cst-core-profile', 'progs/core_profile.c',
  dependencies : [cst_dep, egl_dep, gl_dep])
# auto: native, no error line; an emulating backend asked for: one error line, then native.
foreach backend, errors : {'auto' : '0', 'clip' : '1'}
  test('core-profile-' + backend, find_program('drivers/core_profile.sh'),
    args : [cst_launcher, cst_core, backend, errors],
    depends : [cubeshim_lib], suite : ['functional', 'integration'], timeout : 60)
endforeach
