#include "settings_panel.hpp"

#include <libgimp/gimp.h>
#include <libgimp/gimpui.h>

#include <cmath>
#include <string>

#include "setting_control.hpp"
#include "toolkit.hpp"

namespace fur::ui {

struct SettingsPanel::Control {
  SettingsPanel* panel = nullptr;
  BoundControl bound;
  Slider slider;  // a slider with its spin button
  GtkWidget* auto_toggle = nullptr;
  GtkWidget* toggle = nullptr;
  GtkWidget* combo = nullptr;
  GtkWidget* color = nullptr;

  fur::Settings& settings() { return panel->settings_; }

  // What the user changed, into the settings.
  static void adjusted(void* data) {
    auto* c = static_cast<Control*>(data);
    if (c->panel->refreshing_) return;
    c->bound.set_value(c->settings(), slider_value(c->slider));
    c->panel->changed();
  }
  static void auto_toggled(GtkToggleButton* button, Control* c) {
    const bool automatic = gtk_toggle_button_get_active(button);
    set_slider_sensitive(c->slider, !automatic);
    if (c->panel->refreshing_) return;
    c->bound.set_auto(c->settings(), automatic, slider_value(c->slider));
    c->panel->changed();
  }
  static void toggled(GtkToggleButton* button, Control* c) {
    if (c->panel->refreshing_) return;
    c->bound.set_value(c->settings(), gtk_toggle_button_get_active(button) ? 1.0 : 0.0);
    c->panel->changed();
  }
  static void chosen(GtkWidget* combo, Control* c) {
    gint value = 0;
    if (c->panel->refreshing_ || !gimp_int_combo_box_get_active(GIMP_INT_COMBO_BOX(combo), &value)) return;
    c->bound.set_value(c->settings(), value);
    c->panel->changed();
  }
  static void colored(GtkWidget* button, Control* c) {
    if (c->panel->refreshing_) return;
    c->bound.set_color(c->settings(), color_of(button));
    c->panel->changed();
  }

  // What the settings hold, into the widget.
  void show() {
    const fur::Settings& s = settings();
    const double value = bound.value(s);
    if (bound.kind == WidgetKind::slider) {
      const bool automatic = std::isnan(value);
      if (!automatic) set_slider_value(slider, value);
      if (auto_toggle) gtk_toggle_button_set_active(GTK_TOGGLE_BUTTON(auto_toggle), automatic);
    } else if (toggle) {
      gtk_toggle_button_set_active(GTK_TOGGLE_BUTTON(toggle), value != 0.0);
    } else if (combo) {
      gimp_int_combo_box_set_active(GIMP_INT_COMBO_BOX(combo), static_cast<gint>(value));
    } else if (color) {
      show_color(color, bound.color(s));
    }
  }
};

namespace {

using Control = SettingsPanel::Control;

void add_slider(GtkWidget* form, int row, Control& c) {
  const std::string tip = c.bound.tooltip();
  c.slider = attach_slider(form, row, c.bound.label().c_str(), c.bound.slider_value(c.settings()),
                           c.bound.slider_range(), tip.c_str());
  on_slider_changed(c.slider, Control::adjusted, &c);
  if (c.bound.has_auto()) {
    c.auto_toggle = gtk_check_button_new_with_label("Auto");
    gimp_help_set_help_data(c.auto_toggle, tip.c_str(), nullptr);
    attach_extra(form, row, c.auto_toggle);
    g_signal_connect(c.auto_toggle, "toggled", G_CALLBACK(Control::auto_toggled), &c);
  }
}

void add_toggle(GtkWidget* form, int row, Control& c) {
  c.toggle = gtk_check_button_new_with_mnemonic(c.bound.label().c_str());
  gimp_help_set_help_data(c.toggle, c.bound.tooltip().c_str(), nullptr);
  attach_wide(form, row, c.toggle);
  g_signal_connect(c.toggle, "toggled", G_CALLBACK(Control::toggled), &c);
}

void add_choice(GtkWidget* form, int row, Control& c) {
  c.combo = gimp_int_combo_box_new(nullptr, 0, nullptr);
  for (const auto& [value, label] : c.bound.choices())
    gimp_int_combo_box_append(GIMP_INT_COMBO_BOX(c.combo), GIMP_INT_STORE_VALUE, value, GIMP_INT_STORE_LABEL,
                              label.c_str(), -1);
  gimp_help_set_help_data(c.combo, c.bound.tooltip().c_str(), nullptr);
  attach_labelled(form, row, c.bound.label().c_str(), c.combo, 2, false);
  g_signal_connect(c.combo, "changed", G_CALLBACK(Control::chosen), &c);
}

void add_color(GtkWidget* form, int row, Control& c) {
  const std::string title = c.bound.label();
  c.color = new_color_button(title.c_str());
  gimp_help_set_help_data(c.color, c.bound.tooltip().c_str(), nullptr);
  attach_labelled(form, row, title.c_str(), c.color, 1, true);
  g_signal_connect(c.color, "color-changed", G_CALLBACK(Control::colored), &c);
}

}  // namespace

SettingsPanel::SettingsPanel(std::span<const DialogTab> tabs, fur::Settings& settings,
                             std::function<void()> on_change)
    : tabs_(tabs), settings_(settings), on_change_(std::move(on_change)) {}

SettingsPanel::~SettingsPanel() = default;

GtkWidget* SettingsPanel::section_frame(const DialogSection& section) {
  GtkWidget* frame = gimp_frame_new(std::string(section.title).c_str());
  GtkWidget* form = new_form(static_cast<int>(section.controls.size()));
  gtk_container_add(GTK_CONTAINER(frame), form);
  int row = 0;
  for (const SettingControl& layout : section.controls) {
    auto c = std::make_unique<Control>();
    c->panel = this;
    c->bound = bind_control(layout);
    switch (c->bound.kind) {
      case WidgetKind::color: add_color(form, row, *c); break;
      case WidgetKind::toggle: add_toggle(form, row, *c); break;
      case WidgetKind::choice: add_choice(form, row, *c); break;
      case WidgetKind::slider: add_slider(form, row, *c); break;
    }
    controls_.push_back(std::move(c));
    ++row;
  }
  gtk_widget_show_all(frame);
  if (section.lighting_model) model_sections_.emplace_back(frame, &section);
  return frame;
}

void SettingsPanel::add_pages(GtkNotebook* notebook) {
  for (const DialogTab& tab : tabs_) {
    GtkWidget* box = new_box(GTK_ORIENTATION_VERTICAL, 12);
    gtk_container_set_border_width(GTK_CONTAINER(box), 12);
    for (const DialogSection& section : tab.sections)
      gtk_box_pack_start(GTK_BOX(box), section_frame(section), FALSE, FALSE, 0);
    // Long tabs scroll instead of making the dialog taller than the screen.
    GtkWidget* page = scrolled_page(box);
    gtk_widget_show_all(page);
    gtk_notebook_append_page(notebook, page, gtk_label_new_with_mnemonic(std::string(tab.title).c_str()));
  }
  refresh();
}

void SettingsPanel::refresh() {
  refreshing_ = true;
  for (auto& c : controls_) c->show();
  refreshing_ = false;
  update_model_sections();
}

void SettingsPanel::update_model_sections() {
  for (auto [frame, section] : model_sections_) gtk_widget_set_sensitive(frame, section_applies(*section, settings_));
}

void SettingsPanel::changed() {
  update_model_sections();
  if (on_change_) on_change_();
}

}  // namespace fur::ui
