# SPDX-License-Identifier: MIT
# cubeshim — EXT_texture_cube_map for unmodified OpenGL programs, over any host GL.
project('cubeshim', ['c', 'cpp'],
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=1.0.0',
  default_options : ['c_std=c11', 'cpp_std=c++17', 'warning_level=2',
                     'buildtype=debugoptimized', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
fs = import('fs')

# -fvisibility=hidden: only what CS_EXPORT marks leaves libcubeshim.so.
add_project_arguments(cc.get_supported_arguments([
    '-fvisibility=hidden',
    '-D_GNU_SOURCE',          # RTLD_NEXT, dlvsym, dladdr
    '-Wno-unused-parameter',  # GL entry points often ignore arguments by design
    '-Wshadow',
    '-Wstrict-prototypes',
    '-Wmissing-prototypes',
    '-Werror=implicit-function-declaration',
    # GCC 12.2 at -O2 miscompiles float<->double rounding through SLP vectorization (found and
    # tested by src/core's test_toolchain_roundtrip); the layer and backends round the same way.
    '-fno-tree-slp-vectorize',
  ]), language : 'c')
add_project_arguments('-fvisibility=hidden', '-D_GNU_SOURCE', language : 'cpp')

# Host GL and friends.  libcubeshim.so itself links none of them: it finds the host at run time,
# so that an OSMesa-only program does not suddenly get libGL's symbols ahead of OSMesa's.
osmesa_dep = dependency('osmesa')
egl_dep = dependency('egl')
gl_dep = dependency('gl')
glfw_dep = dependency('glfw3')
oiio_dep = dependency('OpenImageIO')
glu_dep = dependency('glu')
glut_dep = dependency('glut', required : false)
if not glut_dep.found()
  glut_dep = cc.find_library('glut')
endif
dl_dep = cc.find_library('dl')
m_dep = cc.find_library('m')
threads_dep = dependency('threads')

py = find_program('python3')
gl_xml = get_option('gl_xml')
if gl_xml == ''
  gl_xml = '/usr/share/khronos-api/gl.xml'
endif
if not fs.exists(gl_xml)
  error('Khronos gl.xml not found at ' + gl_xml + ' (Debian package khronos-api; scripts/setup installs it)')
endif

inc_public = include_directories('include')

subdir('src')
foreach d : ['conformance', 'samples', 'tests']
  if fs.exists(d / 'meson.build')
    subdir(d)
  endif
endforeach

# build/cubeshim: the launcher, pointing at the library in this build tree; the installed one
# points at the installed library.
launcher = configure_file(input : 'src/cubeshim.in', output : 'cubeshim',
  configuration : {'LIBCUBESHIM' : meson.current_build_dir() / 'src' / 'libcubeshim.so'})
configure_file(input : 'src/cubeshim.in', output : 'cubeshim-installed',
  configuration : {'LIBCUBESHIM' : get_option('prefix') / get_option('libdir') / 'libcubeshim.so'})
install_data(meson.current_build_dir() / 'cubeshim-installed', rename : 'cubeshim',
  install_dir : get_option('bindir'), install_mode : 'rwxr-xr-x')

install_headers('include/GL/cubemap_ext.h', subdir : 'GL')
pkg = import('pkgconfig')
pkg.generate(
  name : 'cubeshim',
  description : 'EXT_texture_cube_map for legacy OpenGL programs: drop-in header and interposer',
  url : 'https://example.org/cubeshim',
  variables : ['preload=${libdir}/libcubeshim.so', 'launcher=${prefix}/' + get_option('bindir') + '/cubeshim'],
)

if fs.exists('tools/accuracy/meson.build')
  subdir('tools/accuracy')
endif

# Issue 4 parts 1, 6, 7 (branch difftest): the host trace check, piglit under clip, differential
# testing.  After the launcher, which their tests run.
foreach d : ['tests/trace', 'tests/difftest', 'tests/piglit-clip']
  if fs.exists(d / 'meson.build')
    subdir(d)
  endif
endforeach
