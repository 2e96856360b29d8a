# SPDX-License-Identifier: MIT
# tests/trace: issue 4, part 1 — under an emulating backend no cube-map enumerant, cube texgen
# mode or cube enable reaches the host, shown by apitrace's tracer preloaded after the layer.
# Here a representative share (four conformance sections, one sample, per backend) and the
# controls that show the check can fail; scripts/trace-check runs the whole suite and every
# sample.  The backend tests skip (77) while their backend is not built.

tr_py = find_program('python3')
tr_launcher = meson.project_build_root() / 'cubeshim'
tr_conform = meson.project_build_root() / 'conformance' / 'cubeshim-conform'
tr_samples = meson.project_build_root() / 'samples'
tr_sections = ['texgen', 'dlist', 'multitex', 'attrib']
tr_section_args = []
foreach s : tr_sections
  tr_section_args += ['--section', s]
endforeach
tr_depends = [cubeshim_lib]
if is_variable('cubeshim_conform')
  tr_depends += [cubeshim_conform]
endif

tr_selftest = executable('trace-selftest', 'trace_selftest.c', dependencies : [egl_dep, gl_dep])
test('trace-scanner-selftest', tr_py, args : [files('trace_selftest.py'), tr_selftest],
  timeout : 60, suite : 'trace')

# Negative controls: the raw host and the native backend send cube values, and the harness
# must see them (the raw host: the program's own calls; native: what the layer forwards).
foreach be : ['raw', 'native']
  test('trace-control-' + be, tr_py,
    args : [files('trace_run.py'), '--launcher', tr_launcher, '--backend', be,
            '--expect', 'hits', '--conform', tr_conform, '--section', 'tokens',
            '--section', 'texgen'],
    depends : tr_depends, timeout : 120, suite : 'trace')
endforeach
test('trace-control-native-sample', tr_py,
  args : [files('trace_run.py'), '--launcher', tr_launcher, '--backend', 'native',
          '--expect', 'hits', '--samples-dir', tr_samples, '--sample', 'cubemap'],
  depends : tr_depends, timeout : 120, suite : 'trace')

foreach be : ['clip', 'spheremap', 'paraboloid']
  test('trace-' + be + '-conform', tr_py,
    args : [files('trace_run.py'), '--launcher', tr_launcher, '--backend', be,
            '--expect', 'clean', '--conform', tr_conform] + tr_section_args,
    depends : tr_depends, timeout : 180, suite : 'trace')
  test('trace-' + be + '-sample', tr_py,
    args : [files('trace_run.py'), '--launcher', tr_launcher, '--backend', be,
            '--expect', 'clean', '--samples-dir', tr_samples, '--sample', 'cubemap'],
    depends : tr_depends, timeout : 120, suite : 'trace')
endforeach
