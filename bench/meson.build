benchmark_dep = dependency('benchmark')

# Kernels and stages, timed with Google Benchmark. Run build/bench/bench_NAME,
# or all of them with: meson test -C build --benchmark
bench_depth = executable('bench_depth', files('bench_depth.cpp'),
  dependencies : [fur_internal_dep, benchmark_dep])
benchmark('depth', bench_depth, timeout : 600)

bench_grow = executable('bench_grow', files('bench_grow.cpp'),
  dependencies : [fur_internal_dep, benchmark_dep])
benchmark('grow', bench_grow, timeout : 600)

bench_shading = executable('bench_shading', files('bench_shading.cpp'),
  dependencies : [fur_internal_dep, benchmark_dep])
benchmark('shading', bench_shading, timeout : 600)

# The whole render: `build/bench/bench_render [standard|preview]`.
bench_render = executable('bench_render', files('bench_render.cpp'),
  dependencies : [fur_dep])
benchmark('render', bench_render, timeout : 900)

# The live preview's latency, from a change of a setting to its first frame:
# `build/bench/bench_preview [CHANGES]`.
bench_preview = executable('bench_preview', files('bench_preview.cpp'),
  dependencies : [fur_dep])
benchmark('preview', bench_preview, timeout : 900)

# fur's cost around its work, a first and a second run with one babl cache:
# `bench/bench_startup.sh build/cli/fur`.
if get_option('cli')
  benchmark('startup', find_program('bench_startup.sh'), args : [fur_exe.full_path()],
    depends : fur_exe, timeout : 300)
endif

# The GIMP plug-in's own overhead on a 12-megapixel image, in gimp-console:
# `bench/bench_plugin.sh build/plugin/gimp2/fur` (or plugin/gimp3/fur for GIMP 3).
if gimp_dep.found()
  benchmark('plugin', find_program('bench_plugin.sh'), args : [fur_plugin.full_path()],
    depends : fur_plugin, timeout : 900)
endif
if gimp3_dep.found()
  benchmark('plugin3', find_program('bench_plugin.sh'), args : [fur_plugin3.full_path()],
    depends : fur_plugin3, timeout : 900)
endif

# Fur against Blender's Cycles on the same strands (needs tools/setup --reference):
# `bench/bench_cycles.sh build/cli/fur`.
if get_option('cli') and find_program('blender', required : false).found()
  benchmark('cycles', find_program('bench_cycles.sh'), args : [fur_exe.full_path()],
    depends : fur_exe, timeout : 1800)
endif
