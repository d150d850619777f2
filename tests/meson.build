gtest_dep = dependency('gtest', main : true)

# Unit tests of the engine, one file per stage or concept.
core_tests = {
  'settings' : files('core/test_settings.cpp', 'core/test_preset.cpp',
    'core/test_shipped_presets.cpp', 'core/coloured_scenes.cpp'),
  'depth_equations' : files('core/test_depth_equations.cpp'),
  'bilateral_grid' : files('core/test_bilateral_grid.cpp'),
  'shape_prior' : files('core/test_shape_prior.cpp'),
  'recover_depth' : files('core/test_recover_depth.cpp', 'core/synthetic_scenes.cpp'),
  'grow' : files('core/test_grow.cpp'),
  'hair_file' : files('core/test_hair_file.cpp'),
  'lights' : files('core/test_lights.cpp'),
  'shading' : files('core/test_shading.cpp'),
  'physical_hair' : files('core/test_physical_hair.cpp'),
  'marschner' : files('core/test_marschner.cpp'),
  'model_chart' : files('core/test_model_chart.cpp', 'core/png_file.cpp'),
  'fur_shadows' : files('core/test_fur_shadows.cpp'),
  'render_kernels' : files('core/test_pixel_fragments.cpp', 'core/test_tile_bins.cpp', 'core/test_key_sort.cpp',
                               'core/test_piece_cover.cpp'),
  'fast_math' : files('core/test_fast_math.cpp'),
  'debug_check' : files('core/test_debug_check.cpp', 'core/test_debug_check_off.cpp'),
  'render' : files('core/test_render.cpp', 'core/test_light_sampler.cpp'),
  'render_quality' : files('core/test_render_quality.cpp'),
  'glass' : files('core/test_glass.cpp'),
  'strand_preview' : files('core/test_strand_preview.cpp'),
  'depth_mesh' : files('core/test_depth_mesh.cpp'),
  'relief' : files('core/test_relief.cpp'),
  'preset_library' : files('core/test_preset_library.cpp'),
  'add_fur' : files('core/test_add_fur.cpp', 'core/synthetic_scenes.cpp'),
  'reflectance' : files('core/test_reflectance.cpp', 'core/coloured_scenes.cpp'),
  'fur_color' : files('core/test_fur_color.cpp', 'core/coloured_scenes.cpp'),
  'preview_session' : files('core/test_downsample.cpp', 'core/test_settings_equal.cpp',
    'core/test_preview_session.cpp', 'core/test_preview_worker.cpp', 'core/preview_scene.cpp',
    'core/synthetic_scenes.cpp'),
}
foreach name, sources : core_tests
  exe = executable('test_' + name, sources,
    include_directories : include_directories('core'),
    dependencies : [fur_internal_dep, gtest_dep])
  test(name, exe, suite : 'core', protocol : 'gtest', timeout : 300,
    env : {'FUR_PRESETS' : meson.project_source_root() / 'presets'})
endforeach

if get_option('cli')
  # Files in every format the CLI reads, written with GEGL by the tests themselves.
  sample_files_lib = static_library('fur_sample_files', files('cli/sample_files.cpp'),
    dependencies : [image_io_dep])
  sample_files_dep = declare_dependency(link_with : sample_files_lib,
    include_directories : include_directories('cli'), dependencies : [image_io_dep])

  test('image_io', executable('test_image_io',
      files('cli/test_load_formats.cpp', 'cli/test_load_errors.cpp', 'cli/test_save.cpp', 'cli/test_tone_map.cpp',
        'cli/io_test_images.cpp', 'cli/io_expectations.cpp', 'cli/gegl_environment.cpp'),
      dependencies : [sample_files_dep, gtest_dep]),
    suite : 'cli', protocol : 'gtest', timeout : 300)

  # Its own program: the first file a process reads must load before anything
  # else has used GEGL, which test_image_io's sample files always do first.
  test('image_first_load', executable('test_first_load', files('cli/test_first_load.cpp'),
      dependencies : [sample_files_dep, gtest_dep]),
    suite : 'cli', protocol : 'gtest', timeout : 60)

  # The end-to-end tests run the installed `fur` (tools/test installs into a
  # staging folder first); FUR_BIN names it, and they fail clearly without it.
  fur_bin = get_option('fur_bin')
  if fur_bin == ''
    fur_bin = fur_exe.full_path()
  endif
  test('fur_command', executable('test_fur_command',
      files('cli/test_fur_depth.cpp', 'cli/test_fur_grow.cpp', 'cli/test_fur_render.cpp', 'cli/test_fur_glass.cpp',
        'cli/test_fur_settings.cpp',
        'cli/run_fur.cpp',
        'core/synthetic_scenes.cpp'),
      include_directories : include_directories('core'),
      dependencies : [sample_files_dep, gtest_dep, glm_dep]),
    suite : 'cli', protocol : 'gtest', timeout : 600,
    env : {'FUR_BIN' : fur_bin, 'FUR_PRESETS' : meson.project_source_root() / 'presets'},
    depends : fur_exe)

  # What a run of the installed `fur` leaves around it and reads at start.
  test('fur_startup', executable('test_fur_startup',
      files('cli/test_fur_startup.cpp', 'cli/io_test_images.cpp', 'cli/run_fur.cpp'),
      dependencies : [sample_files_dep, gtest_dep]),
    suite : 'cli', protocol : 'gtest', timeout : 120, env : {'FUR_BIN' : fur_bin},
    depends : fur_exe)

  # README's "Many photos at once": its GNU parallel command, run as printed.
  test('many_photos', find_program('cli/many_photos.sh'),
    args : [fur_bin, meson.project_source_root() / 'README.md'],
    env : {'FUR_PRESETS' : meson.project_source_root() / 'presets'},
    suite : 'cli', timeout : 300, depends : fur_exe)
endif

# The GIMP plug-ins inside the real gimp-console (and gimp under Xvfb for
# undo). FUR_PLUGIN names the plug-in under test: the build tree's, or the
# installed one when tools/test sets -Dplugin_bin (-Dplugin3_bin for GIMP 3).
if gimp_dep.found() or gimp3_dep.found()
  # The plug-in's own pixel conversions, without GIMP.
  test('plugin_samples', executable('test_plugin_samples',
      files('gimp/test_sample_codec.cpp', meson.project_source_root() / 'plugin' / 'common' / 'sample_codec.cpp'),
      include_directories : include_directories('../plugin/common'),
      dependencies : [fur_dep, gtest_dep]),
    suite : 'gimp', protocol : 'gtest', timeout : 60)
endif

# What the dialogs show and do, checked against the settings table (no GTK needed).
test('dialog_layout', executable('test_dialog_layout', files('ui/test_dialog_layout.cpp',
    'ui/test_setting_control.cpp', 'ui/test_preset_choices.cpp', 'ui/test_preview_feed.cpp',
    'ui/test_dialog_model.cpp', 'core/preview_scene.cpp', 'core/synthetic_scenes.cpp'),
    include_directories : include_directories('core'),
    dependencies : [fur_ui_common_dep, fur_internal_dep, gtest_dep]),
  suite : 'ui', protocol : 'gtest', timeout : 120,
  env : {'FUR_PRESETS' : meson.project_source_root() / 'presets'})

# The batch tests drive GIMP 2.10 and GIMP 3 alike (gimp/gimp_batch.hpp):
# FUR_GIMP_MAJOR picks the programs and the Script-Fu helpers file.
gimp_harness = files('gimp/fur_scenario.cpp', 'gimp/exported_layer.cpp', 'gimp/gimp_batch.cpp',
  'gimp/gimp_process.cpp', 'gimp/virtual_display.cpp', 'cli/run_fur.cpp', 'cli/gegl_environment.cpp',
  'core/synthetic_scenes.cpp')
gimp_batch_tests = files('gimp/test_plugin_batch.cpp', 'gimp/test_plugin_errors.cpp',
  'gimp/test_plugin_matches_cli.cpp', 'gimp/test_plugin_cancel.cpp', 'gimp/test_plugin_glass.cpp')

if get_option('cli') and gimp_dep.found()
  plugin_bin = get_option('plugin_bin')
  if plugin_bin == ''
    plugin_bin = fur_plugin.full_path()
  endif
  # GIMP 2.10 also: the last values of interactive runs (kept by the plug-in
  # itself), the GTK 2 dialog and undo in gimp-2.10's interface.
  test('gimp_plugin', executable('test_gimp_plugin', gimp_batch_tests, gimp_harness,
      files('gimp/test_plugin_run_modes.cpp', 'gimp/test_plugin_dialog.cpp', 'gimp/preview_on_screen.cpp',
        'gimp/test_plugin_undo.cpp'),
      include_directories : include_directories('core'),
      cpp_args : ['-DFUR_GIMP_MAJOR=2',
        '-DFUR_GIMP_TEST_HELPERS="' + meson.current_source_dir() / 'gimp' / 'fur_test.scm' + '"'],
      dependencies : [sample_files_dep, gtest_dep, glm_dep]),
    suite : 'gimp', protocol : 'gtest', timeout : 900, is_parallel : false,
    env : {'FUR_PLUGIN' : plugin_bin, 'FUR_BIN' : fur_bin,
      'FUR_PRESETS' : meson.project_source_root() / 'presets'},
    depends : [fur_plugin, fur_exe])
endif

# The GIMP 3 plug-in inside the real gimp-console-3.0 (and gimp-3.0 under
# Xvfb for the dialog and undo); -Dplugin3_bin names the installed one.
if get_option('cli') and gimp3_dep.found()
  plugin3_bin = get_option('plugin3_bin')
  if plugin3_bin == ''
    plugin3_bin = fur_plugin3.full_path()
  endif
  # GIMP 3 also: the GTK 3 dialog, its last values kept by GIMP's config, undo.
  test('gimp3_plugin', executable('test_gimp3_plugin', gimp_batch_tests, gimp_harness,
      files('gimp/test_plugin_dialog.cpp', 'gimp/preview_on_screen.cpp', 'gimp/test_plugin_undo.cpp',
        'gimp/test_plugin_last_values3.cpp'),
      include_directories : include_directories('core'),
      cpp_args : ['-DFUR_GIMP_MAJOR=3',
        '-DFUR_GIMP_TEST_HELPERS="' + meson.current_source_dir() / 'gimp' / 'fur_test3.scm' + '"'],
      dependencies : [sample_files_dep, gtest_dep, glm_dep]),
    suite : 'gimp3', protocol : 'gtest', timeout : 900, is_parallel : false,
    env : {'FUR_PLUGIN' : plugin3_bin, 'FUR_BIN' : fur_bin,
      'FUR_PRESETS' : meson.project_source_root() / 'presets'},
    depends : [fur_plugin3, fur_exe])
endif
