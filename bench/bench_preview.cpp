// The live preview's latency (issue goal on the 2-core reference machine):
// from a change of a setting to the first preview image, at most 0.3 s on a
// 512 x 512 preview of the render issue's preview scene (the standard look,
// whose quick pass is bench_render's preview scene).
//
// A PreviewWorker is opened as the dialog opens it (one request, waited for
// to its full frame); then each change is timed from request() to the
// arrival of that request's quick frame:
// - regrow: hair_length 0.03 <-> 0.035, which regrows the strands;
// - colour: strand_variation 0.1 <-> 0.15, which only reshades them;
// both made with the worker idle, and
// - regrow while the full pass runs: the change made while the previous
//   change's full frame renders, as a user dragging a slider makes it; the
//   changes come ever later into the full pass, from its start to its end.
//
// `bench_preview [CHANGES]`: CHANGES of each kind (default 10).

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "bench_scene.hpp"
#include "fur/preview_session.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// When each (request, pass) arrived, for the benchmark's thread to wait on.
class Arrivals {
 public:
  fur::PreviewWorker::Deliver deliver() {
    return [this](fur::PreviewFrame frame, const std::string& error) {
      if (!error.empty()) {
        std::fprintf(stderr, "bench_preview: %s\n", error.c_str());
        std::exit(1);
      }
      std::lock_guard lock(mutex_);
      arrived_[{frame.request, frame.pass}] = Clock::now();
      changed_.notify_all();
    };
  }

  Clock::time_point wait_for(std::uint64_t request, fur::PreviewPass pass) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return arrived_.count({request, pass}) > 0; });
    return arrived_[{request, pass}];
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::pair<std::uint64_t, fur::PreviewPass>, Clock::time_point> arrived_;
};

void print_latencies(const char* kind, std::vector<double> latencies) {
  std::printf("%s:", kind);
  for (double l : latencies) std::printf(" %.3f", l);
  std::sort(latencies.begin(), latencies.end());
  const std::size_t n = latencies.size();
  const double median = n % 2 ? latencies[n / 2] : 0.5 * (latencies[n / 2 - 1] + latencies[n / 2]);
  std::printf("\n  median %.3f s, max %.3f s\n", median, latencies.back());
}

struct Bench {
  Arrivals arrivals;
  fur::PreviewWorker worker;
  fur::Settings settings;

  Bench(fur::PreviewInputs inputs, fur::Settings settings)
      : worker(std::move(inputs), arrivals.deliver()), settings(std::move(settings)) {}

  // Applies `change`, requests, and returns the request's number and the
  // seconds until its quick frame.
  std::pair<std::uint64_t, double> time_change(const std::function<void(fur::Settings&)>& change) {
    change(settings);
    const Clock::time_point start = Clock::now();
    const std::uint64_t request = worker.request(settings, fur::PreviewView::fur);
    return {request, seconds_between(start, arrivals.wait_for(request, fur::PreviewPass::quick))};
  }

  // Changes made with the worker idle: each waits for the full frame before the next.
  std::vector<double> idle_changes(int count, const std::function<void(fur::Settings&, int)>& change) {
    std::vector<double> latencies;
    for (int i = 0; i < count; ++i) {
      const auto [request, latency] = time_change([&](fur::Settings& s) { change(s, i); });
      latencies.push_back(latency);
      arrivals.wait_for(request, fur::PreviewPass::full);
    }
    return latencies;
  }

  // Changes made while the previous change's full pass renders, each a
  // little later into it, so that every stage of it is interrupted.
  std::vector<double> changes_during_full_pass(int count, double full_pass_seconds,
                                               const std::function<void(fur::Settings&, int)>& change) {
    std::vector<double> latencies;
    std::uint64_t request = 0;
    for (int i = 0; i <= count; ++i) {
      if (i > 0) {
        const double into = full_pass_seconds * (i - 0.5) / count;
        std::this_thread::sleep_for(std::chrono::duration<double>(into));
      }
      double latency;
      std::tie(request, latency) = time_change([&](fur::Settings& s) { change(s, i); });
      if (i > 0) latencies.push_back(latency);  // the first follows an idle worker
    }
    arrivals.wait_for(request, fur::PreviewPass::full);
    return latencies;
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int changes = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  fur::PreviewInputs inputs;
  fur::bench::photo_like(fur::bench::kPreviewSize, inputs.photo, inputs.mask);
  Bench bench(std::move(inputs), fur::bench::standard_settings());

  const Clock::time_point open = Clock::now();
  const std::uint64_t first = bench.worker.request(bench.settings, fur::PreviewView::fur);
  const double quick = seconds_between(open, bench.arrivals.wait_for(first, fur::PreviewPass::quick));
  const double full = seconds_between(open, bench.arrivals.wait_for(first, fur::PreviewPass::full));
  std::printf("preview %dx%d of the standard look: opened, quick frame after %.3f s, full frame after %.3f s\n",
              fur::bench::kPreviewSize, fur::bench::kPreviewSize, quick, full);

  const auto hair_length = [](fur::Settings& s, int i) { s.grow.hair_length = i % 2 ? 0.03f : 0.035f; };
  const auto strand_variation = [](fur::Settings& s, int i) { s.shade.strand_variation = i % 2 ? 0.1f : 0.15f; };
  print_latencies("regrow (hair_length), idle worker", bench.idle_changes(changes, hair_length));
  print_latencies("colour (strand_variation), idle worker", bench.idle_changes(changes, strand_variation));
  print_latencies("regrow (hair_length) during the full pass",
                  bench.changes_during_full_pass(changes, full - quick, hair_length));
  return 0;
}
