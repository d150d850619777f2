#include "setting_control.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>
#include <variant>

#include "fur/srgb.hpp"

namespace fur::ui {
namespace {

double read_field(const SettingInfo& info, const fur::Settings& settings) {
  // field_of hands out a pointer for writing; reading through it leaves the settings as they are.
  return std::visit(
      [](auto* value) -> double {
        using V = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<V, std::string>) return 0.0;
        else if constexpr (std::is_enum_v<V>) return static_cast<double>(static_cast<int>(*value));
        else return static_cast<double>(*value);
      },
      info.field_of(const_cast<fur::Settings&>(settings)));
}

void write_field(const SettingInfo& info, fur::Settings& settings, double v) {
  std::visit(
      [v](auto* value) {
        using V = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<V, float>) *value = static_cast<float>(v);
        else if constexpr (std::is_same_v<V, int>) *value = static_cast<int>(std::lround(v));
        else if constexpr (std::is_same_v<V, bool>) *value = v != 0.0;
        else if constexpr (std::is_enum_v<V>) *value = static_cast<V>(std::lround(v));
      },
      info.field_of(settings));
}

const SettingInfo& setting(std::string_view key) {
  const SettingInfo* info = find_setting(key);
  if (!info) {
    std::fprintf(stderr, "the dialog layout names an unknown setting '%.*s'\n", int(key.size()), key.data());
    std::abort();
  }
  return *info;
}

// The sibling of a colour's red key ("fur_diffuse_r" -> "fur_diffuse_g").
const SettingInfo& color_component(std::string_view red_key, char component) {
  std::string key(red_key);
  key.back() = component;
  return setting(key);
}

}  // namespace

BoundControl bind_control(const SettingControl& layout) {
  BoundControl c;
  c.layout = &layout;
  c.info = &setting(layout.key);
  if (layout.kind == ControlKind::color) {
    c.kind = WidgetKind::color;
    c.green = &color_component(layout.key, 'g');
    c.blue = &color_component(layout.key, 'b');
  } else if (c.info->type == SettingType::toggle) {
    c.kind = WidgetKind::toggle;
  } else if (c.info->type == SettingType::choice) {
    c.kind = WidgetKind::choice;
  }
  return c;
}

std::string BoundControl::tooltip() const {
  if (kind == WidgetKind::color)
    return std::string(info->key.substr(0, info->key.size() - 2)) + "_r, _g, _b: " + std::string(info->description);
  std::string tip = std::string(info->key) + ": " + std::string(info->description);
  if (info->type == SettingType::number || info->type == SettingType::integer) {
    tip += " (" + describe_range(*info);
    if (!info->unit.empty()) tip += "; " + std::string(info->unit);
    tip += ")";
  }
  return tip;
}

SliderRange BoundControl::slider_range() const {
  SliderRange r;
  const bool own_range = layout->slider_max > layout->slider_min;
  r.lower = own_range ? std::max(layout->slider_min, info->min) : info->min;
  r.upper = own_range ? std::min(layout->slider_max, info->max) : info->max;
  const bool integer = info->type == SettingType::integer;
  r.step = integer ? 1.0 : (r.upper - r.lower) / 100.0;
  r.page = integer ? std::max(1.0, std::round((r.upper - r.lower) / 10.0)) : (r.upper - r.lower) / 10.0;
  // Enough digits to move the slider in steps of a thousandth of its range.
  r.digits = integer ? 0 : std::clamp(static_cast<int>(std::ceil(-std::log10((r.upper - r.lower) / 1000.0))), 0, 5);
  r.spin_limited = !own_range;
  r.spin_min = info->min;
  r.spin_max = info->max;
  return r;
}

double BoundControl::value(const fur::Settings& settings) const { return read_field(*info, settings); }

double BoundControl::slider_value(const fur::Settings& settings) const {
  const double v = value(settings);
  if (!std::isnan(v)) return v;
  const SliderRange r = slider_range();
  return std::clamp(1.0, r.lower, r.upper);
}

void BoundControl::set_value(fur::Settings& settings, double v) const { write_field(*info, settings, v); }

void BoundControl::set_auto(fur::Settings& settings, bool automatic, double slider) const {
  set_value(settings, automatic ? std::numeric_limits<double>::quiet_NaN() : slider);
}

std::vector<std::pair<int, std::string>> BoundControl::choices() const {
  // The table's label where the choice has one, else its number.
  std::vector<std::pair<int, std::string>> entries;
  for (std::size_t i = 0; i < info->choices.size(); ++i) {
    const int choice = info->choices[i];
    entries.emplace_back(choice, i < info->choice_labels.size() ? std::string(info->choice_labels[i])
                                                                 : std::to_string(choice));
  }
  return entries;
}

SrgbColor BoundControl::color(const fur::Settings& settings) const {
  return {fur::linear_to_srgb(float(read_field(*info, settings))),
          fur::linear_to_srgb(float(read_field(*green, settings))),
          fur::linear_to_srgb(float(read_field(*blue, settings)))};
}

void BoundControl::set_color(fur::Settings& settings, SrgbColor c) const {
  write_field(*info, settings, fur::srgb_to_linear(float(c.r)));
  write_field(*green, settings, fur::srgb_to_linear(float(c.g)));
  write_field(*blue, settings, fur::srgb_to_linear(float(c.b)));
}

bool section_applies(const DialogSection& section, const fur::Settings& settings) {
  return !section.lighting_model || *section.lighting_model == settings.shade.lighting_model;
}

}  // namespace fur::ui
