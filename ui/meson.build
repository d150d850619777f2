# The plug-in's dialogs (GTK 2 through gimpui): settings, presets, live preview.
gimpui_dep = dependency('gimpui-2.0', version : '>=2.10', include_type : 'system')

# What the dialogs show, without GTK: the unit tests check it against the settings table.
fur_dialog_layout = static_library('fur_dialog_layout', files('dialog_layout.cpp'),
  dependencies : [fur_dep])

fur_ui = static_library('fur_ui',
  files('settings_panel.cpp', 'preset_menu.cpp', 'map_pickers.cpp', 'live_preview.cpp',
    'settings_dialog.cpp'),
  link_with : fur_dialog_layout,
  dependencies : [fur_dep, gimp_dep, gimpui_dep])

fur_ui_dep = declare_dependency(link_with : fur_ui,
  include_directories : include_directories('.'), dependencies : [gimpui_dep])
