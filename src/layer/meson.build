layer_sources = files('context.c', 'current.c', 'dlhook.c', 'dltramp.S', 'hostlib.c', 'log.c',
                      'probe.c', 'shadow.c', 'track.c', 'wsi.c')
# The layer without the emulation front end: the geometry tests (tests/emu_geom) link their own
# library from it with a stand-in for the plan.  Emulation sources go below this line.
layer_base_sources = layer_sources

# The emulating front end (issue 4): API half.
layer_sources += files('emu.c', 'emu_api.c', 'emu_api_image.c', 'emu_api_lists.c',
                       'emu_api_param.c', 'emu_plan.c')

# The front end's geometry half (emu-geom): immediate mode, arrays, evaluators, lists, emission.
emu_geom_sources = files('emu_begin.c', 'emu_bezier.c', 'emu_emit.c', 'emu_geom.c',
                         'emu_geom_arrays.c', 'emu_geom_eval.c', 'emu_lists.c')
layer_sources += emu_geom_sources
