// The preview's thread: the newest request, quick and then full, each frame
// delivered unless a newer request has come meanwhile.

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <thread>

#include "fur/error.hpp"
#include "fur/preview_session.hpp"

namespace fur {
namespace {

struct Request {
  std::uint64_t number = 0;
  Settings settings;
  PreviewView view = PreviewView::fur;
};

// A frame, or the message of why there is none.
struct Outcome {
  PreviewFrame frame;
  std::string error;
  bool cancelled = false;
};

// The relief and the glass read neither the strands nor the render
// settings: their quick frame is their full one.
bool depends_on_pass(PreviewView view) { return view == PreviewView::fur || view == PreviewView::strands; }

}  // namespace

struct PreviewWorker::State {
  State(PreviewInputs inputs, Deliver deliver) : session(std::move(inputs)), deliver(std::move(deliver)) {}

  void run();
  std::optional<Request> next_request(std::uint64_t served);
  void serve(const Request& request);
  Outcome render(const Request& request, PreviewPass pass);
  bool superseded(std::uint64_t number);

  PreviewSession session;  // the worker's thread alone uses it
  const Deliver deliver;

  std::mutex mutex;  // guards what follows, up to `cancel`
  std::condition_variable wake;
  bool stopping = false;
  Request newest;  // number 0: none yet
  // Set by each request and by the destructor; the render in progress checks it.
  std::atomic<bool> cancel{false};

  std::thread thread;
};

void PreviewWorker::State::run() {
  std::uint64_t served = 0;
  while (const std::optional<Request> request = next_request(served)) {
    served = request->number;
    serve(*request);
  }
}

// Waits for a request newer than `served` and takes it; none when stopping.
std::optional<Request> PreviewWorker::State::next_request(std::uint64_t served) {
  std::unique_lock lock(mutex);
  wake.wait(lock, [&] { return stopping || newest.number > served; });
  if (stopping) return std::nullopt;
  // Cleared under the lock: a request that comes after it cancels this one.
  cancel.store(false);
  return newest;
}

bool PreviewWorker::State::superseded(std::uint64_t number) {
  std::lock_guard lock(mutex);
  return stopping || newest.number != number;
}

void PreviewWorker::State::serve(const Request& request) {
  Outcome quick = render(request, PreviewPass::quick);
  if (quick.cancelled || superseded(request.number)) return;
  const bool failed = !quick.error.empty();
  // The full frame of a view that ignores the pass is the quick one again.
  std::optional<Outcome> full;
  if (!failed && !depends_on_pass(request.view)) {
    full = quick;
    full->frame.pass = PreviewPass::full;
  }
  // Only this thread delivers, in request order, so no older frame can
  // follow a newer one even though a request may come during deliver.
  deliver(std::move(quick.frame), quick.error);
  if (failed || superseded(request.number)) return;
  if (!full) full = render(request, PreviewPass::full);
  if (full->cancelled || superseded(request.number)) return;
  deliver(std::move(full->frame), full->error);
}

Outcome PreviewWorker::State::render(const Request& request, PreviewPass pass) {
  Outcome outcome;
  try {
    outcome.frame = session.render(request.settings, request.view, pass, Progress({}, &cancel));
  } catch (const Cancelled&) {
    outcome.cancelled = true;
  } catch (const Error& e) {
    outcome.error = e.what();
  } catch (const std::bad_alloc&) {
    outcome.error = "not enough memory for the preview; a smaller preview needs less";
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  outcome.frame.view = request.view;
  outcome.frame.pass = pass;
  outcome.frame.request = request.number;
  return outcome;
}

PreviewWorker::PreviewWorker(PreviewInputs inputs, Deliver deliver)
    : state_(std::make_unique<State>(std::move(inputs), std::move(deliver))) {
  state_->thread = std::thread([state = state_.get()] { state->run(); });
}

PreviewWorker::~PreviewWorker() {
  {
    std::lock_guard lock(state_->mutex);
    state_->stopping = true;
    state_->cancel.store(true);
  }
  state_->wake.notify_all();
  state_->thread.join();
}

std::uint64_t PreviewWorker::request(const Settings& settings, PreviewView view) {
  std::uint64_t number;
  {
    std::lock_guard lock(state_->mutex);
    number = state_->newest.number + 1;
    state_->newest = Request{number, settings, view};
    state_->cancel.store(true);
  }
  state_->wake.notify_one();
  return number;
}

}  // namespace fur
