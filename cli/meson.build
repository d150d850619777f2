openexr_dep = dependency('OpenEXR')
png_dep = dependency('libpng')
cli11_dep = dependency('CLI11')

# Image files in and out (GEGL, OpenEXR): shared by the command and its tests.
image_io_lib = static_library('fur_image_io',
  files('io/gegl_session.cpp', 'io/log_capture.cpp', 'io/file_checks.cpp',
    'io/file_format.cpp', 'io/structure_check.cpp', 'io/check_png.cpp', 'io/check_jpeg.cpp',
    'io/check_pnm.cpp', 'io/radiance.cpp', 'io/stored_pixels.cpp', 'io/load.cpp',
    'io/tone_map.cpp', 'io/save_png.cpp', 'io/exr_file.cpp', 'io/png_file.cpp'),
  dependencies : [fur_dep, gegl_dep, babl_dep, openexr_dep, png_dep])
image_io_dep = declare_dependency(link_with : image_io_lib,
  include_directories : include_directories('.'),
  dependencies : [fur_dep, gegl_dep, babl_dep, openexr_dep, png_dep])

fur_exe = executable('fur',
  files('main.cpp', 'progress_line.cpp', 'common_options.cpp', 'command_depth.cpp',
    'command_grow.cpp', 'command_render.cpp', 'command_glass.cpp', 'output_files.cpp'),
  dependencies : [image_io_dep, cli11_dep],
  cpp_args : ['-DFUR_VERSION="' + meson.project_version() + '"'],
  install : true)
