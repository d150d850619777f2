# The GIMP 2.10 plug-in: GIMP glue around libfur (the engine stays in core/).
gimp_plugin_deps = [fur_dep, gimp_dep, fur_ui_dep, dependency('gegl-0.4'), dependency('babl')]

# GIMP runs <plug-in folder>/fur/fur; the presets go beside it, where the
# plug-in looks for them first. `meson install --tags plugin` installs only these.
if get_option('plugin_install') == 'user'
  config_home = run_command('sh', '-c', 'echo "${XDG_CONFIG_HOME:-$HOME/.config}"',
    check : true).stdout().strip()
  gimp_plugin_folder = config_home / 'GIMP' / '2.10' / 'plug-ins' / 'fur'
else
  gimp_plugin_folder = gimp_dep.get_variable(pkgconfig : 'gimplibdir') / 'plug-ins' / 'fur'
endif

fur_plugin = executable('fur',
  files('main.cpp', 'procedure.cpp', 'glass_procedure.cpp', 'procedure_params.cpp', 'arguments.cpp',
    'run.cpp', 'add_fur_to_image.cpp', 'add_glass_to_image.cpp', 'layer_output.cpp',
    'job_inputs.cpp', 'object_mask.cpp', 'canvas_pixels.cpp', 'linear_light.cpp',
    'stored_layout.cpp', 'stored_rows.cpp', 'stored_values.cpp', 'sample_codec.cpp', 'item_names.cpp',
    'fur_layer_output.cpp', 'progress_bar.cpp', 'phase_timing.cpp', 'preset_folders.cpp',
    'dialogs.cpp'),
  dependencies : gimp_plugin_deps,
  cpp_args : ['-DFUR_VERSION="' + meson.project_version() + '"',
    '-DFUR_PRESETS_DIR="' + get_option('prefix') / get_option('datadir') / 'fur' / 'presets' + '"'],
  install : true,
  install_dir : gimp_plugin_folder,
  install_tag : 'plugin')

install_subdir(meson.project_source_root() / 'presets', install_dir : gimp_plugin_folder,
  install_tag : 'plugin')
