// PreviewWorker: the session in its own thread, the newest request first.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fur/preview_session.hpp"
#include "preview_scene.hpp"

namespace fur {
namespace {

using test::kPreviewSize;
using test::preview_inputs;
using test::preview_settings;

struct Delivery {
  PreviewFrame frame;
  std::string error;
};

// Keeps what the worker delivers, for the test's thread to wait on.
class Deliveries {
 public:
  PreviewWorker::Deliver deliver() {
    return [this](PreviewFrame frame, const std::string& error) {
      std::lock_guard lock(mutex_);
      all_.push_back({std::move(frame), error});
      arrived_.notify_all();
    };
  }

  // Waits (at most a minute) until `done` holds for what has arrived; a copy of it.
  std::vector<Delivery> wait_until(const std::function<bool(const std::vector<Delivery>&)>& done) {
    std::unique_lock lock(mutex_);
    EXPECT_TRUE(arrived_.wait_for(lock, std::chrono::minutes(1), [&] { return done(all_); }))
        << "timed out with " << all_.size() << " deliveries";
    return all_;
  }

  std::vector<Delivery> wait_for_frame(std::uint64_t request, PreviewPass pass) {
    return wait_until([&](const std::vector<Delivery>& all) {
      return !all.empty() && all.back().frame.request == request && all.back().frame.pass == pass;
    });
  }

  std::vector<Delivery> all() {
    std::lock_guard lock(mutex_);
    return all_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<Delivery> all_;
};

TEST(PreviewWorker, DeliversTheQuickFrameThenTheFullOne) {
  Deliveries deliveries;
  const Settings settings = preview_settings();
  PreviewWorker worker(preview_inputs(), deliveries.deliver());
  const std::uint64_t request = worker.request(settings, PreviewView::fur);
  EXPECT_EQ(request, 1u);
  const std::vector<Delivery> all = deliveries.wait_for_frame(request, PreviewPass::full);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].frame.pass, PreviewPass::quick);
  PreviewSession session(preview_inputs());
  for (const Delivery& d : all) {
    EXPECT_EQ(d.error, "");
    EXPECT_EQ(d.frame.request, request);
    EXPECT_EQ(d.frame.view, PreviewView::fur);
    EXPECT_EQ(d.frame.width, kPreviewSize);
    EXPECT_EQ(d.frame.rgba, session.render(settings, PreviewView::fur, d.frame.pass).rgba);
  }
}

TEST(PreviewWorker, OnlyTheNewestOfManyRequestsIsRenderedToTheEnd) {
  Deliveries deliveries;
  PreviewWorker worker(preview_inputs(), deliveries.deliver());
  Settings settings = preview_settings();
  std::uint64_t newest = 0;
  for (int i = 0; i < 12; ++i) {
    settings.grow.hair_length = 0.02f + 0.002f * i;  // each regrows the strands
    newest = worker.request(settings, PreviewView::fur);
  }
  EXPECT_EQ(newest, 12u);
  const std::vector<Delivery> all = deliveries.wait_for_frame(newest, PreviewPass::full);
  // Request numbers never go back, and each request shows quick, then full.
  for (std::size_t i = 1; i < all.size(); ++i) {
    const PreviewFrame &before = all[i - 1].frame, &frame = all[i].frame;
    EXPECT_LE(before.request, frame.request);
    if (before.request == frame.request) {
      EXPECT_EQ(before.pass, PreviewPass::quick);
      EXPECT_EQ(frame.pass, PreviewPass::full);
    } else {
      EXPECT_EQ(frame.pass, PreviewPass::quick);
    }
  }
  for (const Delivery& d : all) EXPECT_EQ(d.error, "");
  // The last frame is the newest settings' full frame.
  PreviewSession session(preview_inputs());
  EXPECT_EQ(all.back().frame.rgba, session.render(settings, PreviewView::fur, PreviewPass::full).rgba);
  // Nothing arrives after it.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(deliveries.all().size(), all.size());
}

TEST(PreviewWorker, ARequestDuringTheFullPassCancelsIt) {
  Deliveries deliveries;
  PreviewWorker worker(preview_inputs(), deliveries.deliver());
  Settings slow = preview_settings();
  slow.render.samples = 64;  // a full pass that takes long
  slow.grow.hair_density = 200000.0f;
  const std::uint64_t first = worker.request(slow, PreviewView::fur);
  deliveries.wait_for_frame(first, PreviewPass::quick);
  const std::uint64_t second = worker.request(preview_settings(), PreviewView::fur);
  const std::vector<Delivery> all = deliveries.wait_for_frame(second, PreviewPass::full);
  ASSERT_GE(all.size(), 3u);
  EXPECT_EQ(all[all.size() - 2].frame.request, second);
  EXPECT_EQ(all[all.size() - 2].frame.pass, PreviewPass::quick);
  // The first request's full frame either came before the second request or not at all.
  for (std::size_t i = 0; i + 2 < all.size(); ++i) EXPECT_EQ(all[i].frame.request, first);
}

TEST(PreviewWorker, ViewsThatIgnoreThePassShowTheSameFrameTwice) {
  Deliveries deliveries;
  PreviewWorker worker(preview_inputs(), deliveries.deliver());
  const std::uint64_t request = worker.request(preview_settings(), PreviewView::relief);
  const std::vector<Delivery> all = deliveries.wait_for_frame(request, PreviewPass::full);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].frame.pass, PreviewPass::quick);
  EXPECT_EQ(all[0].frame.view, PreviewView::relief);
  EXPECT_EQ(all[0].frame.rgba, all[1].frame.rgba);
  EXPECT_FALSE(all[0].frame.rgba.empty());
}

TEST(PreviewWorker, DeliversAnErrorAsAMessageAndGoesOn) {
  Deliveries deliveries;
  PreviewWorker worker(preview_inputs(), deliveries.deliver());
  Settings bad = preview_settings();
  bad.grow.g_x = bad.grow.g_y = bad.grow.g_z = 0.0f;
  const std::uint64_t failing = worker.request(bad, PreviewView::fur);
  std::vector<Delivery> all = deliveries.wait_until([](const auto& all) { return !all.empty(); });
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NE(all[0].error.find("styling direction"), std::string::npos) << all[0].error;
  EXPECT_EQ(all[0].frame.request, failing);
  EXPECT_EQ(all[0].frame.width, 0);
  EXPECT_TRUE(all[0].frame.rgba.empty());
  const std::uint64_t good = worker.request(preview_settings(), PreviewView::fur);
  all = deliveries.wait_for_frame(good, PreviewPass::full);
  EXPECT_EQ(all.size(), 3u);  // the error alone, then quick and full
  EXPECT_EQ(all.back().error, "");
}

TEST(PreviewWorker, AnEmptyMaskIsDeliveredAsAnError) {
  Deliveries deliveries;
  PreviewInputs inputs = preview_inputs();
  inputs.mask = Image(kPreviewSize, kPreviewSize, 1, 0.0f);
  PreviewWorker worker(std::move(inputs), deliveries.deliver());
  worker.request(preview_settings(), PreviewView::strands);
  const std::vector<Delivery> all = deliveries.wait_until([](const auto& all) { return !all.empty(); });
  EXPECT_FALSE(all[0].error.empty());
  EXPECT_TRUE(all[0].frame.rgba.empty());
}

TEST(PreviewWorker, DeliverMayRequestAgain) {
  Deliveries deliveries;
  const PreviewWorker::Deliver keep = deliveries.deliver();
  std::atomic<PreviewWorker*> worker_of_deliver{nullptr};
  std::atomic<bool> asked{false};
  PreviewWorker worker(preview_inputs(), [&](PreviewFrame frame, const std::string& error) {
    keep(std::move(frame), error);
    if (!asked.exchange(true)) worker_of_deliver.load()->request(preview_settings(), PreviewView::relief);
  });
  worker_of_deliver = &worker;
  worker.request(preview_settings(), PreviewView::fur);
  const std::vector<Delivery> all = deliveries.wait_for_frame(2, PreviewPass::full);
  EXPECT_EQ(all.front().frame.request, 1u);
  EXPECT_EQ(all.back().frame.view, PreviewView::relief);
}

TEST(PreviewWorker, StopsWhileRendering) {
  Deliveries deliveries;
  {
    PreviewWorker worker(preview_inputs(), deliveries.deliver());
    Settings slow = preview_settings();
    slow.render.samples = 256;
    slow.grow.hair_density = 500000.0f;
    const std::uint64_t request = worker.request(slow, PreviewView::fur);
    deliveries.wait_for_frame(request, PreviewPass::quick);
  }  // the full pass is running: the destructor cancels it
  EXPECT_EQ(deliveries.all().size(), 1u);
}

TEST(PreviewWorker, StopsWithoutARequest) {
  Deliveries deliveries;
  { PreviewWorker worker(preview_inputs(), deliveries.deliver()); }
  EXPECT_TRUE(deliveries.all().empty());
}

}  // namespace
}  // namespace fur
