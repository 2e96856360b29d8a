# SPDX-License-Identifier: MIT
# tests/piglit-clip: issue 4, part 6 — piglit's cube map and texgen tests give the raw host's
# result through `cubeshim --backend clip`, and a GLSL program sampling an emulated cube map
# gets one clear error line.  Each test skips (77) while the clip backend is not built.

pc_py = find_program('python3')
pc_launcher = meson.project_build_root() / 'cubeshim'

# name, piglit command line (before -auto -fbo)
pc_tests = [
  ['cubemap', ['cubemap']],
  ['cubemap-npot', ['cubemap', 'npot']],
  ['cubemap-mismatch', ['cubemap-mismatch']],
  ['texgen', ['texgen']],
  ['gl-1.0-texgen', ['gl-1.0-texgen']],
  ['unusual-order', ['arb_texture_cube_map-unusual-order']],
]
foreach t : pc_tests
  test('piglit-clip-' + t[0], pc_py,
    args : [files('piglit_clip.py'), '--launcher', pc_launcher, '--backend', 'clip'] + t[1],
    depends : [cubeshim_lib], timeout : 120, suite : 'piglit-clip')
endforeach

pc_glsl_cube = executable('glsl-cube', 'glsl_cube.c',
  dependencies : [osmesa_dep])
test('piglit-clip-glsl-one-error', pc_py,
  args : [files('glsl_error.py'), '--launcher', pc_launcher, '--program', pc_glsl_cube,
          '--backend', 'clip'],
  depends : [cubeshim_lib], timeout : 60, suite : 'piglit-clip')
