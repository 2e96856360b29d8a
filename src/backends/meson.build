backend_sources = files('backends.c', 'native.c')

# clip (issue 4, part 3) runs over the emulation front end (src/layer/emu_*.c, branches emu-api
# and emu-geom); a tree without it builds libcubeshim without clip.
clip_have_front = fs.exists(meson.current_source_dir() / '..' / 'layer' / 'emu_api.c') and \
  fs.exists(meson.current_source_dir() / '..' / 'layer' / 'emu_geom.c')
clip_pure_sources = files('clip_split.c')
clip_sources = files('clip.c', 'clip_build.c', 'clip_cache.c', 'clip_emit.c', 'clip_light.c', 'clip_probe.c', 'clip_sched.c', 'clip_split.c')
if clip_have_front
  backend_sources += clip_sources
endif
configure_file(output : 'clip_config.h',
  configuration : {'CS_HAVE_CLIP' : clip_have_front ? 1 : 0})

# spheremap and paraboloid (issue 4, part 4), over the emulation front end (src/layer/emu_*.c).
fallback_sources = files('fallback_maps.c', 'spheremap.c', 'paraboloid.c')
backend_sources += fallback_sources
