// `fur grow` end to end: the installed binary on real files.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "fur/hair_file.hpp"
#include "fur/settings.hpp"
#include "image_io.hpp"
#include "run_fur.hpp"
#include "sphere_photo.hpp"

namespace fur {
namespace {

using test::SampleFormat;

struct Photo : test::SpherePhoto {
  test::FurRun grow(std::vector<std::string> args) const { return run("grow", args); }
  std::filesystem::path grey_map(const std::string& name, float left, float right) {
    Image map(96, 96, 1);
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) map.at(x, y) = x < 48 ? left : right;
    auto file = dir.file(name);
    test::write_sample(file, map, SampleFormat::pgm, test::SampleValues::stored);
    return file;
  }
};

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FurGrow, WritesAHairFileAndAPreview) {
  Photo photo;
  auto hair = photo.dir.file("fur.hair"), preview = photo.dir.file("preview.png");
  test::FurRun run = photo.grow({"-o", hair.string(), "--preview", preview.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("grew "), std::string::npos) << run.err;
  Strands strands = read_hair_file(hair);
  ASSERT_GT(strands.strand_count(), 500u);
  EXPECT_EQ(strands.segments, Settings().grow.hair_segments);
  // Every root lies in a pixel quad with some of the object at its corners.
  for (std::size_t i = 0; i < strands.strand_count(); ++i) {
    const glm::vec3 r = strands.root(i);
    const int x0 = static_cast<int>(std::floor(r.x - 0.5f)), y0 = static_cast<int>(std::floor(r.y - 0.5f));
    float corners = 0.0f;
    for (int y = std::max(y0, 0); y <= std::min(y0 + 1, 95); ++y)
      for (int x = std::max(x0, 0); x <= std::min(x0 + 1, 95); ++x) corners += photo.scene.mask.at(x, y);
    ASSERT_GT(corners, 0.0f) << r.x << "," << r.y;
  }
  cli::LoadedImage drawn = cli::load_image(preview);
  ASSERT_EQ(drawn.color.width, 96);
  double changed = 0;
  for (std::size_t i = 0; i < drawn.color.pixels.size(); ++i)
    changed += std::abs(drawn.color.pixels[i] - photo.scene.rgb.pixels[i]);
  EXPECT_GT(changed / drawn.color.pixels.size(), 0.01);  // lines over a dimmed photo
}

TEST(FurGrow, DensityMapHalvesTheCountAndBlackGrowsNothing) {
  Photo photo;
  auto full = photo.dir.file("full.hair"), half = photo.dir.file("half.hair"), none = photo.dir.file("none.hair");
  ASSERT_EQ(photo.grow({"-o", full.string()}).exit_code, 0);
  ASSERT_EQ(photo.grow({"-o", half.string(), "--density", photo.grey_map("d.pgm", 0.5f, 0.5f).string()}).exit_code, 0);
  test::FurRun black = photo.grow({"-o", none.string(), "--density", photo.grey_map("k.pgm", 0, 0).string()});
  ASSERT_EQ(black.exit_code, 0) << black.err;
  EXPECT_NE(black.err.find("no strands grew"), std::string::npos) << black.err;
  const double n_full = read_hair_file(full).strand_count(), n_half = read_hair_file(half).strand_count();
  EXPECT_NEAR(n_half / n_full, 0.5, 0.05);
  EXPECT_EQ(read_hair_file(none).strand_count(), 0u);
}

TEST(FurGrow, DirectionMapCombsTheFur) {
  Photo photo;
  Image comb(96, 96, 3, 0.5f);
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) comb.at(x, y, 0) = 1.0f;  // stored red 255: comb right
  auto map = photo.dir.file("comb.ppm"), hair = photo.dir.file("c.hair");
  test::write_sample(map, comb, SampleFormat::ppm, test::SampleValues::stored);
  ASSERT_EQ(photo.grow({"-o", hair.string(), "--direction", map.string(), "--set", "g_strength=0"}).exit_code, 0);
  Strands strands = read_hair_file(hair);
  double dx = 0;
  for (std::size_t i = 0; i < strands.strand_count(); ++i) dx += strands.tip(i).x - strands.root(i).x;
  EXPECT_GT(dx / strands.strand_count(), 0.5);
}

TEST(FurGrow, SameSeedSameFileWithOneAndTwoThreads) {
  Photo photo;
  auto a = photo.dir.file("a.hair"), b = photo.dir.file("b.hair"), c = photo.dir.file("c.hair");
  ASSERT_EQ(photo.grow({"-o", a.string(), "--threads", "1"}).exit_code, 0);
  ASSERT_EQ(photo.grow({"-o", b.string(), "--threads", "2"}).exit_code, 0);
  ASSERT_EQ(photo.grow({"-o", c.string(), "--set", "seed=2"}).exit_code, 0);
  EXPECT_EQ(bytes_of(a), bytes_of(b));
  EXPECT_NE(bytes_of(a), bytes_of(c));
}

TEST(FurGrow, MapOfAnotherSizeIsAnError) {
  Photo photo;
  auto small = photo.dir.file("small.pgm"), hair = photo.dir.file("x.hair");
  test::write_sample(small, Image(50, 40, 1, 1.0f), SampleFormat::pgm, test::SampleValues::stored);
  test::FurRun run = photo.grow({"-o", hair.string(), "--length", small.string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("length map"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("50x40"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(hair));
}

// A 400x2 strip grows about 400 / 8 = 50 pixels a unit of hair_density:
// 399 / 50^2 x 5e5 = 79,800 strands, where a shorter-edge unit grew 49.9
// million (251 s, 18.9 GB).
TEST(FurGrow, AThinStripGrowsAFewTimesHairDensityAtMost) {
  test::ScratchDir dir;
  auto input = dir.file("strip.png"), hair = dir.file("x.hair");
  test::write_sample(input, Image(400, 2, 4, 1.0f), SampleFormat::png8_rgba);
  test::FurRun run = test::run_fur({"grow", input.string(), "-o", hair.string(), "--set", "hair_density=500000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::size_t at = run.err.find("grew ");
  ASSERT_NE(at, std::string::npos) << run.err;
  const long strands = std::stol(run.err.substr(at + 5));
  EXPECT_NEAR(strands, 79800, 800) << run.err;
}

// FUR_MEMORY_LIMIT caps what a job may take: a render of the sphere at its
// defaults needs a few hundred MiB, so 64 MiB refuses it, with the estimate,
// before the strands are allocated; growing alone needs less.
TEST(FurGrow, AJobThatWouldNotFitIsRefusedWithTheEstimate) {
  Photo photo;
  auto out = photo.dir.file("r.png"), hair = photo.dir.file("x.hair");
  setenv("FUR_MEMORY_LIMIT", "64M", 1);
  test::FurRun render = photo.run("render", {"-o", out.string()});
  test::FurRun grow = photo.run("grow", {"-o", hair.string(), "--set", "hair_density=10000000"});
  test::FurRun small = photo.run("grow", {"-o", hair.string(), "--set", "hair_density=100000"});
  unsetenv("FUR_MEMORY_LIMIT");
  EXPECT_EQ(render.exit_code, 1) << render.err;
  EXPECT_NE(render.err.find("rendering them would need about"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find("shadow maps"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find("more than the 64 MiB available; lower hair_density"), std::string::npos) << render.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(grow.exit_code, 1) << grow.err;
  EXPECT_NE(grow.err.find("would grow"), std::string::npos) << grow.err;
  EXPECT_NE(grow.err.find("more than the 64 MiB available"), std::string::npos) << grow.err;
  EXPECT_EQ(small.exit_code, 0) << small.err;
  EXPECT_TRUE(std::filesystem::exists(hair));
}

// When the photo's planes are most of the estimate (a 1500x1500 photo with
// 503 strands: 352 MiB of images against 90 MiB of shadow maps and 18 MiB of
// camera samples), the refusal says so and asks for a smaller photo, as fewer
// strands would not make it fit. One thread, as each thread's samples count:
// on 64 cores they alone would outweigh the images.
TEST(FurGrow, APhotoTooBigForMemoryIsRefusedAskingForASmallerOne) {
  test::ScratchDir dir;
  const int size = 1500;
  Image photo(size, size, 3, 0.5f), mask(size, size, 1, 0.0f);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) mask.at(x, y) = std::hypot(x - size / 2, y - size / 2) < size / 3 ? 1.0f : 0.0f;
  auto input = dir.file("big.png"), mask_file = dir.file("mask.pgm"), out = dir.file("r.png");
  test::write_sample(input, photo, SampleFormat::png8);
  test::write_sample(mask_file, mask, SampleFormat::pgm, test::SampleValues::stored);
  setenv("FUR_MEMORY_LIMIT", "200M", 1);
  test::FurRun render = test::run_fur({"render", input.string(), "--mask", mask_file.string(), "-o", out.string(),
                                       "--set", "hair_density=2000", "--set", "light_count=4", "--threads", "1"});
  unsetenv("FUR_MEMORY_LIMIT");
  EXPECT_EQ(render.exit_code, 1) << render.err;
  EXPECT_NE(render.err.find("strands on the 1500x1500 photo would need about"), std::string::npos) << render.err;
  EXPECT_NE(render.err.find("more than the 200 MiB available; scale the photo down"), std::string::npos)
      << render.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace fur
