// The toolkit's widgets for GIMP 3: GTK 3 and gimpui 3.

#include "toolkit.hpp"

#include <algorithm>
#include <cmath>

#include <libgimp/gimp.h>
#include <libgimp/gimpui.h>

namespace fur::ui {
namespace {

// Colour buttons hold GeglColors; the dialogs speak sRGB-encoded doubles.
const Babl* srgb_format() { return babl_format("R'G'B'A double"); }

// Characters the spin button needs to show any value of its range whole:
// GIMP 3 sizes it from the digits alone, so "0.0300" showed as "0.030".
int spin_width_chars(const SliderRange& r) {
  const double widest = std::max(std::abs(r.spin_min), std::abs(r.spin_max));
  const int integer_digits = widest >= 10.0 ? static_cast<int>(std::floor(std::log10(widest))) + 1 : 1;
  return integer_digits + (r.digits > 0 ? r.digits + 1 : 0) + (r.spin_min < 0.0 ? 1 : 0) + 1;
}

}  // namespace

GtkWidget* new_box(GtkOrientation orientation, int spacing) { return gtk_box_new(orientation, spacing); }

void align_label(GtkWidget* label, float x) { gtk_label_set_xalign(GTK_LABEL(label), x); }

GtkWidget* scrolled_page(GtkWidget* content) {
  GtkWidget* scrolled = gtk_scrolled_window_new(nullptr, nullptr);
  gtk_scrolled_window_set_policy(GTK_SCROLLED_WINDOW(scrolled), GTK_POLICY_NEVER, GTK_POLICY_AUTOMATIC);
  gtk_container_add(GTK_CONTAINER(scrolled), content);
  gtk_viewport_set_shadow_type(GTK_VIEWPORT(gtk_bin_get_child(GTK_BIN(scrolled))), GTK_SHADOW_NONE);
  // GTK 3 sizes a scrolled window to nothing; the sliders want room.
  gtk_widget_set_size_request(scrolled, 480, 440);
  return scrolled;
}

void order_dialog_buttons(GtkWidget* dialog, int reset_response) {
  gimp_dialog_set_alternative_button_order(GTK_DIALOG(dialog), reset_response, GTK_RESPONSE_OK,
                                           GTK_RESPONSE_CANCEL, -1);
}

GtkWidget* new_form(int) {
  GtkWidget* grid = gtk_grid_new();
  gtk_grid_set_column_spacing(GTK_GRID(grid), 6);
  gtk_grid_set_row_spacing(GTK_GRID(grid), 2);
  return grid;
}

void attach_labelled(GtkWidget* form, int row, const char* text, GtkWidget* widget, int columns,
                     bool natural_width) {
  GtkWidget* label = gtk_label_new_with_mnemonic(text);
  gtk_label_set_xalign(GTK_LABEL(label), 0.0);
  gtk_label_set_mnemonic_widget(GTK_LABEL(label), widget);
  gtk_grid_attach(GTK_GRID(form), label, 0, row, 1, 1);
  if (natural_width) gtk_widget_set_halign(widget, GTK_ALIGN_START);
  else gtk_widget_set_hexpand(widget, TRUE);
  gtk_grid_attach(GTK_GRID(form), widget, 1, row, columns, 1);
}

void attach_wide(GtkWidget* form, int row, GtkWidget* widget) { gtk_grid_attach(GTK_GRID(form), widget, 0, row, 3, 1); }

void attach_extra(GtkWidget* form, int row, GtkWidget* widget) {
  gtk_grid_attach(GTK_GRID(form), widget, 3, row, 1, 1);
}

// GIMP 3's scale entry is one widget: label, slider and spin button. Its spin
// button takes the whole range, the slider its own.
Slider attach_slider(GtkWidget* form, int row, const char* label, double value, const SliderRange& r,
                     const char* tooltip) {
  Slider slider;
  slider.widget = gimp_scale_entry_new(label, value, r.spin_min, r.spin_max, static_cast<guint>(r.digits));
  gimp_scale_entry_set_bounds(GIMP_SCALE_ENTRY(slider.widget), r.lower, r.upper, TRUE);
  gimp_label_spin_set_increments(GIMP_LABEL_SPIN(slider.widget), r.step, r.page);
  gtk_entry_set_width_chars(GTK_ENTRY(gimp_label_spin_get_spin_button(GIMP_LABEL_SPIN(slider.widget))),
                            spin_width_chars(r));
  gtk_widget_set_hexpand(slider.widget, TRUE);
  gimp_help_set_help_data(slider.widget, tooltip, nullptr);
  gtk_grid_attach(GTK_GRID(form), slider.widget, 0, row, 3, 1);
  return slider;
}

double slider_value(const Slider& slider) { return gimp_label_spin_get_value(GIMP_LABEL_SPIN(slider.widget)); }

void set_slider_value(const Slider& slider, double value) {
  gimp_label_spin_set_value(GIMP_LABEL_SPIN(slider.widget), value);
}

void set_slider_sensitive(const Slider& slider, bool sensitive) { gtk_widget_set_sensitive(slider.widget, sensitive); }

void on_slider_changed(const Slider& slider, void (*changed)(void*), void* data) {
  g_signal_connect_swapped(slider.widget, "value-changed", G_CALLBACK(changed), data);
}

GtkWidget* new_color_button(const char* title) {
  GeglColor* black = gegl_color_new("black");
  GtkWidget* button = gimp_color_button_new(title, 64, 20, black, GIMP_COLOR_AREA_FLAT);
  g_object_unref(black);
  return button;
}

SrgbColor color_of(GtkWidget* button) {
  GeglColor* color = gimp_color_button_get_color(GIMP_COLOR_BUTTON(button));
  double rgba[4] = {0, 0, 0, 1};
  gegl_color_get_pixel(color, srgb_format(), rgba);
  g_object_unref(color);
  return {rgba[0], rgba[1], rgba[2]};
}

void show_color(GtkWidget* button, SrgbColor color) {
  const double rgba[4] = {color.r, color.g, color.b, 1.0};
  GeglColor* shown = gegl_color_new(nullptr);
  gegl_color_set_pixel(shown, srgb_format(), rgba);
  gimp_color_button_set_color(GIMP_COLOR_BUTTON(button), shown);
  g_object_unref(shown);
}

GtkWidget* new_item_menu(ImageRef image, bool channels) {
  const GimpItemConstraintFunc in_image = [](GimpImage* image, GimpItem*, gpointer data) -> gboolean {
    return image == static_cast<GimpImage*>(data);
  };
  // The menu holds a reference to the image it lists for as long as it lives.
  g_object_ref(image);
  return channels ? gimp_channel_combo_box_new(in_image, image, g_object_unref)
                  : gimp_layer_combo_box_new(in_image, image, g_object_unref);
}

// GimpPreview reads its size from a style property, which CSS sets.
GtkWidget* new_aspect_preview(DrawableRef drawable) {
  GtkWidget* preview = gimp_aspect_preview_new_from_drawable(drawable);
  GtkCssProvider* css = gtk_css_provider_new();
  gtk_css_provider_load_from_data(css, "* { -GimpPreview-size: 512; }", -1, nullptr);
  gtk_style_context_add_provider(gtk_widget_get_style_context(preview), GTK_STYLE_PROVIDER(css),
                                 GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
  g_object_unref(css);
  return preview;
}

}  // namespace fur::ui
