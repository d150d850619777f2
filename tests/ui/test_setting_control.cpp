// A control gets the widget, range, tooltip and value conversions the
// settings table gives its key, whatever toolkit draws it.

#include <gtest/gtest.h>

#include <cmath>

#include "fur/srgb.hpp"
#include "setting_control.hpp"

namespace fur::ui {
namespace {

const SettingControl* layout_of(std::string_view key) {
  for (auto tabs : {fur_dialog_tabs(), glass_dialog_tabs()})
    for (const DialogTab& tab : tabs)
      for (const DialogSection& section : tab.sections)
        for (const SettingControl& c : section.controls)
          if (c.key == key) return &c;
  return nullptr;
}

BoundControl bound(std::string_view key) {
  const SettingControl* layout = layout_of(key);
  EXPECT_NE(layout, nullptr) << key;
  return bind_control(*layout);
}

TEST(SettingControl, EachKeyGetsTheWidgetOfItsType) {
  EXPECT_EQ(bound("hair_length").kind, WidgetKind::slider);
  EXPECT_EQ(bound("samples").kind, WidgetKind::slider);
  EXPECT_EQ(bound("test_light").kind, WidgetKind::toggle);
  EXPECT_EQ(bound("lighting_model").kind, WidgetKind::choice);
  const BoundControl color = bound("fur_diffuse_r");
  EXPECT_EQ(color.kind, WidgetKind::color);
  EXPECT_EQ(color.green->key, "fur_diffuse_g");
  EXPECT_EQ(color.blue->key, "fur_diffuse_b");
}

// g_x: the table only limits it to +-1e6; the layout's slider spans [-1, 1],
// its steps a hundredth and a tenth of that, three digits move it by a thousandth.
TEST(SettingControl, SliderRangeAndStepsFollowTheRange) {
  const BoundControl c = bound("g_x");
  const SliderRange r = c.slider_range();
  EXPECT_EQ(r.lower, -1.0);
  EXPECT_EQ(r.upper, 1.0);
  EXPECT_NEAR(r.step, 0.02, 1e-12);
  EXPECT_NEAR(r.page, 0.2, 1e-12);
  EXPECT_EQ(r.digits, 3);  // 2 / 1000 = 0.002: three decimals
  EXPECT_FALSE(r.spin_limited);
  EXPECT_DOUBLE_EQ(r.spin_min, c.info->min);
  EXPECT_DOUBLE_EQ(r.spin_max, c.info->max);
}

// The seed's slider stops at 1000 while the spin button takes the table's whole range.
TEST(SettingControl, AnIntegerSliderStepsByOne) {
  const BoundControl c = bound("seed");
  const SliderRange r = c.slider_range();
  EXPECT_EQ(r.digits, 0);
  EXPECT_EQ(r.step, 1.0);
  EXPECT_EQ(r.page, 100.0);
  EXPECT_EQ(r.upper, 1000.0);
  EXPECT_GT(r.spin_max, 1000.0);
}

TEST(SettingControl, ATableRangeLimitsTheSpinButtonToo) {
  const SliderRange r = bound("hair_length").slider_range();
  EXPECT_TRUE(r.spin_limited);
  EXPECT_EQ(r.spin_min, r.lower);
  EXPECT_EQ(r.spin_max, r.upper);
}

TEST(SettingControl, ValuesAreReadAndWrittenThroughTheTable) {
  fur::Settings settings;
  const BoundControl length = bound("hair_length");
  length.set_value(settings, 0.08);
  EXPECT_FLOAT_EQ(settings.grow.hair_length, 0.08f);
  EXPECT_NEAR(length.value(settings), 0.08, 1e-7);
  const BoundControl samples = bound("samples");
  samples.set_value(settings, 3.6);  // a slider's value rounds to the whole number
  EXPECT_EQ(samples.value(settings), 4.0);
  bound("test_light").set_value(settings, 1.0);
  EXPECT_EQ(bound("test_light").value(settings), 1.0);
}

// "Auto" is NaN in the settings; unchecked, the slider starts at the neutral 1.
TEST(SettingControl, AutoIsNotANumberAndTheSliderStartsAtOne) {
  const BoundControl c = bound("intensity");
  ASSERT_TRUE(c.has_auto());
  fur::Settings settings;
  c.set_auto(settings, true, 3.0);
  EXPECT_TRUE(std::isnan(c.value(settings)));
  EXPECT_EQ(c.slider_value(settings), 1.0);
  c.set_auto(settings, false, 3.0);
  EXPECT_EQ(c.value(settings), 3.0);
  EXPECT_EQ(c.slider_value(settings), 3.0);
  EXPECT_FALSE(bound("hair_length").has_auto());
}

// sRGB 0.5 is linear 0.2140 (IEC 61966-2-1), and back.
TEST(SettingControl, ColoursAreSrgbOnTheButtonAndLinearInTheSettings) {
  const BoundControl c = bound("fur_diffuse_r");
  fur::Settings settings;
  c.set_color(settings, {0.5, 1.0, 0.0});
  EXPECT_NEAR(c.value(settings), 0.21404, 1e-4);
  EXPECT_NEAR(settings.shade.fur_diffuse_g, 1.0, 1e-6);
  EXPECT_NEAR(settings.shade.fur_diffuse_b, 0.0, 1e-6);
  const SrgbColor back = c.color(settings);
  EXPECT_NEAR(back.r, 0.5, 1e-5);
  EXPECT_NEAR(back.g, 1.0, 1e-5);
  EXPECT_NEAR(back.b, 0.0, 1e-5);
}

TEST(SettingControl, TooltipsNameTheKeyAndItsRange) {
  const BoundControl length = bound("hair_length");
  const std::string tip = length.tooltip();
  EXPECT_EQ(tip.rfind("hair_length: ", 0), 0u) << tip;
  EXPECT_NE(tip.find(describe_range(*length.info)), std::string::npos) << tip;
  EXPECT_EQ(bound("fur_diffuse_r").tooltip().rfind("fur_diffuse_r, _g, _b: ", 0), 0u);
}

TEST(SettingControl, TheLightingModelMenuNamesTheModels) {
  const auto choices = bound("lighting_model").choices();
  ASSERT_EQ(choices.size(), 3u);
  EXPECT_EQ(choices[0], (std::pair<int, std::string>{0, "Kajiya-Kay"}));
  EXPECT_EQ(choices[1], (std::pair<int, std::string>{1, "Marschner et al."}));
  EXPECT_EQ(choices[2], (std::pair<int, std::string>{2, "Physically based"}));
}

// A choice without labels in the table shows its numbers.
TEST(SettingControl, AChoiceWithoutLabelsShowsItsNumbers) {
  const auto choices = bound("shadowmap_resolution").choices();
  ASSERT_FALSE(choices.empty());
  EXPECT_EQ(choices[0], (std::pair<int, std::string>{256, "256"}));
}

// The menu's value is the model's number in and out of the settings.
TEST(SettingControl, TheLightingModelMenuReadsAndWritesTheModel) {
  const BoundControl model = bound("lighting_model");
  fur::Settings settings;
  EXPECT_EQ(model.value(settings), 0.0);
  model.set_value(settings, 2.0);
  EXPECT_EQ(settings.shade.lighting_model, fur::LightingModel::PhysicallyBased);
  settings.shade.lighting_model = fur::LightingModel::Marschner;
  EXPECT_EQ(model.value(settings), 1.0);
}

// Only the chosen model's section is live; the others are greyed.
TEST(SettingControl, SectionsForOneModelApplyWhileItIsChosen) {
  fur::Settings settings;
  settings.shade.lighting_model = fur::LightingModel::Marschner;
  int live = 0, greyed = 0;
  for (const DialogTab& tab : fur_dialog_tabs())
    for (const DialogSection& section : tab.sections) {
      if (!section.lighting_model) {
        EXPECT_TRUE(section_applies(section, settings)) << section.title;
        continue;
      }
      if (!section_applies(section, settings)) {
        ++greyed;
        continue;
      }
      ++live;
      EXPECT_EQ(section.title, "Marschner et al.");
    }
  EXPECT_EQ(live, 1);
  EXPECT_EQ(greyed, 2);
}

}  // namespace
}  // namespace fur::ui
