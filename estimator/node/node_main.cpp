// malt-can-node: the live SocketCAN driver around NodeCore.
//
// One epoll loop: the CAN socket, a 5 ms tick timer, a signalfd (SIGINT,
// SIGTERM: clean shutdown) and an eventfd from the configuration worker.
// Parameter sets are configured on the worker thread (off the hot path) and
// swapped in whole by the loop. Interface down or bus-off: the socket is
// closed and reopened with exponential backoff; the loop never spins.
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/mman.h>
#include <sys/signalfd.h>
#include <sys/timerfd.h>
#include <lcm/lcm-cpp.hpp>
#include <sched.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <atomic>
#include <cstdlib>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "can/socketcan.hpp"
#include "channels.hpp"
#include "malt_rt/force_estimate_t.hpp"
#include "malt_rt/soil_estimate_t.hpp"
#include "fields/input_fields.hpp"
#include "node/node_config.hpp"
#include "node/node_core.hpp"

namespace {

using malt::can::Micros;

Micros monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Micros>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

/// Configures parameter sets on its own thread; hands results back via eventfd.
class ConfigWorker {
 public:
  explicit ConfigWorker(int notify_fd) : notify_fd_(notify_fd), thread_([this] { run(); }) {}
  ~ConfigWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    cv_.notify_one();
    thread_.join();
  }
  void submit(const malt::node::ParamRequest& r) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      request_ = r;
      has_request_ = true;
    }
    cv_.notify_one();
  }
  bool take(malt::node::ParamRequest& r, malt::ConfigResult& result, malt::Modeld& model) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_result_) return false;
    has_result_ = false;
    r = done_request_;
    result = result_;
    model = model_;
    return true;
  }

 private:
  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      cv_.wait(lock, [this] { return quit_ || has_request_; });
      if (quit_) return;
      const malt::node::ParamRequest r = request_;
      has_request_ = false;
      lock.unlock();
      malt::Modeld m;
      const malt::ConfigResult res = malt::Modeld::configure(r.soil, r.intruder, r.options, m);
      lock.lock();
      done_request_ = r;
      result_ = res;
      model_ = m;
      has_result_ = true;
      const std::uint64_t one = 1;
      if (::write(notify_fd_, &one, sizeof one) < 0) { /* the loop polls take() on every tick too */ }
    }
  }
  int notify_fd_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool quit_{false}, has_request_{false}, has_result_{false};
  malt::node::ParamRequest request_{}, done_request_{};
  malt::ConfigResult result_{};
  malt::Modeld model_{};
  std::thread thread_;
};

/// DEPTH and PARAM always; MEASURED_FORCE only when the identifier reads it.
std::vector<malt::can::RxFilter> filters_for(const malt::can::IdConfig& ids, bool identifier) {
  using malt::can::Message;
  std::vector<Message> in{Message::depth, Message::param};
  if (identifier) in.push_back(Message::measured_force);
  std::vector<malt::can::RxFilter> out;
  for (Message m : in) {
    if (!ids.j1939) {
      out.push_back({malt::can::id_of(ids, m), 0x7FF, false});
      continue;
    }
    // Match the PGN (bits 8..25); any priority and, unless pinned, any source.
    // id_of gives MEASURED_FORCE this node's SA: the peer's replaces it here.
    std::uint32_t id = malt::can::id_of(ids, m);
    if (ids.peer_address >= 0) id = (id & ~0xFFU) | static_cast<std::uint32_t>(ids.peer_address);
    out.push_back({id, ids.peer_address >= 0 ? 0x03FFFFFFU : 0x03FFFF00U, true});
  }
  return out;
}

struct Publisher {
  std::unique_ptr<lcm::LCM> bus;
  std::uint8_t buffer[256];
  void publish(const malt::node::NodeCore& core) {
    if (!bus) return;
    malt_rt::force_estimate_t m{};
    m.utime = monotonic_us();
    m.depth = core.last_depth();
    m.force = core.last_force().force;
    m.friction = core.last_force().friction;
    m.cohesion = core.last_force().cohesion;
    m.slope = core.last_force().slope;
    m.status = static_cast<std::int8_t>(core.last_force().status);
    m.flags = static_cast<std::int8_t>(core.last_force().flags);
    m.param_set_id = core.param_set_id();
    const int n = m.encode(buffer, 0, sizeof buffer);  // fixed buffer: no allocation per message on our side
    if (n > 0) bus->publish(malt::channels::force_estimate, buffer, static_cast<unsigned>(n));
  }
  void publish_soil(const malt::node::NodeCore& core) {
    if (!bus) return;
    const malt::SoilEstimate<double>& e = core.last_soil_estimate();
    malt_rt::soil_estimate_t m{};
    m.utime = monotonic_us();
    m.valid = e.valid;
    m.failure_mode = static_cast<std::int8_t>(e.mode);
    m.friction_angle = e.friction_angle;
    m.friction_angle_sigma = e.friction_angle_sigma;
    m.bulk_cohesion = e.bulk_cohesion;
    m.bulk_cohesion_sigma = e.bulk_cohesion_sigma;
    m.surface_offset = e.surface_offset;
    m.surface_offset_sigma = e.surface_offset_sigma;
    m.condition = e.condition;
    m.residual_rms = e.residual_rms;
    m.depth_range = e.depth_range;
    m.accepted = static_cast<std::int32_t>(e.accepted);
    m.ignored = static_cast<std::int32_t>(e.ignored);
    m.rejected = static_cast<std::int32_t>(e.rejected);
    m.outliers = static_cast<std::int32_t>(e.outliers);
    m.flags = static_cast<std::int16_t>(e.flags);
    m.param_set_id = core.param_set_id();
    const int n = m.encode(buffer, 0, sizeof buffer);
    if (n > 0) bus->publish(malt::channels::soil_estimate, buffer, static_cast<unsigned>(n));
  }
};

// The longest --duration: about 31 years; anything longer is "until stopped",
// which is what leaving --duration out says.
constexpr double kMaxDurationS = 1e9;

void usage(std::FILE* to) {
  std::fprintf(to,
               "usage: malt-can-node --config FILE [--duration SECONDS] [--stats]\n"
               "  Receives DEPTH frames, sends FORCE and STATUS (msgs/can/malt_node.dbc).\n"
               "  --config FILE       node configuration (TOML, config/node.example.toml)\n"
               "  --duration SECONDS  stop after this long (> 0; default: until SIGINT/SIGTERM)\n"
               "  --stats             print the node's counters on stdout when it stops\n"
               "  --help              this text\n"
               "exit status: 0 stopped cleanly, 1 cannot run here (no SocketCAN, event loop),\n"
               "  2 bad command line or configuration\n");
}

/// A strictly positive, finite number of seconds, the whole argument.
bool parse_duration(const char* text, double& out) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !std::isfinite(v) || !(v > 0) || v > kMaxDurationS) return false;
  out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string config_path;
  double duration_s = 0;  // 0: until stopped
  bool stats = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--config" && i + 1 < argc) {
      config_path = argv[++i];
    } else if (a == "--duration" && i + 1 < argc) {
      if (!parse_duration(argv[++i], duration_s)) {
        std::fprintf(stderr, "malt-can-node: --duration '%s' must be a number of seconds in (0, %.0g]\n", argv[i],
                     kMaxDurationS);
        return 2;
      }
    } else if (a == "--stats") {
      stats = true;
    } else {
      std::fprintf(stderr, "malt-can-node: unknown or incomplete argument '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  if (config_path.empty()) {
    usage(stderr);
    return 2;
  }
  malt::node::FileConfig cfg;
  std::string error;
  if (!malt::node::load_node_config(config_path, cfg, error)) {
    std::fprintf(stderr, "malt-can-node: %s\n", error.c_str());
    return 2;
  }
  malt::Modeld model;
  const malt::ConfigResult r = malt::Modeld::configure(cfg.soil, cfg.intruder, cfg.options, model);
  if (!r.ok()) {
    std::fprintf(stderr, "malt-can-node: %s: %s\n", config_path.c_str(),
                 malt::fields::rejection(r, cfg.soil, cfg.intruder, cfg.options).c_str());
    return 2;
  }
  if (cfg.process.lock_memory && ::mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    std::fprintf(stderr, "malt-can-node: warning: mlockall failed: %s\n", std::strerror(errno));
  if (cfg.process.realtime_priority > 0) {
    sched_param sp{};
    sp.sched_priority = cfg.process.realtime_priority;
    if (::sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      std::fprintf(stderr, "malt-can-node: warning: SCHED_FIFO %d failed: %s\n", sp.sched_priority, std::strerror(errno));
  }

  malt::node::NodeCore core(cfg.node);
  core.install_model(model, cfg.param_set_id);
  // The file's settings were checked with this very configuration on load.
  const malt::IdentifierConfigResult ir = core.configure_identifier(cfg.soil, cfg.intruder, cfg.options);
  if (!ir.ok()) {
    std::fprintf(stderr, "malt-can-node: %s: identifier: %s (%s)\n", config_path.c_str(), malt::status_name(ir.status),
                 malt::identifier_setting_name(ir.setting));
    return 2;
  }
  Publisher publisher;
  if (!cfg.process.lcm_url.empty()) {
    publisher.bus = std::make_unique<lcm::LCM>(cfg.process.lcm_url);
    if (!publisher.bus->good()) {
      std::fprintf(stderr, "malt-can-node: cannot open LCM URL %s\n", cfg.process.lcm_url.c_str());
      return 2;
    }
  }

  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int sig_fd = ::signalfd(-1, &mask, SFD_CLOEXEC);
  const int timer_fd = ::timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC | TFD_NONBLOCK);
  const int notify_fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  const int ep = ::epoll_create1(EPOLL_CLOEXEC);
  itimerspec tick{};
  tick.it_interval.tv_nsec = 5000000;
  tick.it_value.tv_nsec = 5000000;
  ::timerfd_settime(timer_fd, 0, &tick, nullptr);
  auto watch = [ep](int fd) {
    epoll_event ev{};
    ev.events = EPOLLIN;
    ev.data.fd = fd;
    return ::epoll_ctl(ep, EPOLL_CTL_ADD, fd, &ev) == 0;
  };
  if (sig_fd < 0 || timer_fd < 0 || notify_fd < 0 || ep < 0 || !watch(sig_fd) || !watch(timer_fd) || !watch(notify_fd)) {
    std::fprintf(stderr, "malt-can-node: cannot set up the event loop: %s\n", std::strerror(errno));
    return 1;
  }
  ConfigWorker worker(notify_fd);
  malt::can::SocketCanBus bus;
  const auto filters = filters_for(cfg.node.ids, cfg.node.identifier.enabled);
  double backoff = cfg.process.reconnect_min_s;
  Micros next_attempt = 0;
  const Micros start = monotonic_us();
  bool running = true;
  std::fprintf(stderr, "malt-can-node: %s on %s (%s ids), param set %u\n", config_path.c_str(),
               cfg.process.interface.c_str(), cfg.node.ids.j1939 ? "J1939" : "11-bit", cfg.param_set_id);

  auto send_all = [&](const malt::node::Outputs& out) {
    for (int i = 0; i < out.count && bus.is_open(); ++i) {
      if (!bus.write(out.frames[i], error) && errno != EAGAIN && errno != ENOBUFS) {
        std::fprintf(stderr, "malt-can-node: %s; reconnecting\n", error.c_str());
        core.set_bus_fault(true);
        ::epoll_ctl(ep, EPOLL_CTL_DEL, bus.fd(), nullptr);
        bus.close();
      }
    }
  };

  while (running) {
    const Micros now = monotonic_us();
    if (!bus.is_open() && now >= next_attempt) {
      if (bus.open(cfg.process.interface, filters, error) && watch(bus.fd())) {
        core.set_bus_fault(false);
        backoff = cfg.process.reconnect_min_s;
        std::fprintf(stderr, "malt-can-node: %s up\n", cfg.process.interface.c_str());
      } else if (bus.last_failure() == malt::can::OpenFailure::fatal) {
        std::fprintf(stderr, "malt-can-node: %s; cannot run here, stopping\n", error.c_str());
        return 1;
      } else {  // missing or down: it may come up, so retry with backoff
        core.set_bus_fault(true);
        std::fprintf(stderr, "malt-can-node: %s; retry in %.2f s\n", error.c_str(), backoff);
        next_attempt = now + static_cast<Micros>(backoff * 1e6);
        backoff = std::min(backoff * 2, cfg.process.reconnect_max_s);
      }
    }
    epoll_event events[4];
    const int n = ::epoll_wait(ep, events, 4, 50);
    for (int i = 0; i < n; ++i) {
      const int fd = events[i].data.fd;
      if (fd == sig_fd) {
        running = false;
      } else if (fd == timer_fd) {
        std::uint64_t expirations;
        if (::read(timer_fd, &expirations, sizeof expirations) < 0) { /* spurious wakeup */ }
        const std::uint32_t estimates = core.counters().soil_estimates_out;
        send_all(core.tick(monotonic_us()));
        if (core.counters().soil_estimates_out != estimates) publisher.publish_soil(core);
        if (duration_s > 0 && monotonic_us() - start > static_cast<Micros>(duration_s * 1e6)) running = false;
      } else if (fd == notify_fd) {
        std::uint64_t count;
        if (::read(notify_fd, &count, sizeof count) < 0) { /* nothing pending */ }
        malt::node::ParamRequest req;
        malt::ConfigResult res;
        malt::Modeld m;
        if (worker.take(req, res, m)) {
          core.complete_param_request(req, res, m);
          // A refusal in the words of the configuration file's (the PARAM
          // frames carry angles in degrees, as the file's *_deg keys).
          std::fprintf(stderr, "malt-can-node: parameter set %u %s%s\n", req.set_id, res.ok() ? "accepted" : "rejected: ",
                       res.ok() ? "" : malt::fields::rejection(res, req.soil, req.intruder, req.options).c_str());
        }
      } else if (bus.is_open() && fd == bus.fd()) {
        for (;;) {  // drain the socket
          malt::can::Frame f;
          const malt::can::ReadResult rr = bus.read(f, error);
          if (rr == malt::can::ReadResult::none) break;
          if (rr == malt::can::ReadResult::frame) {
            const malt::node::Outputs out = core.on_frame(f, monotonic_us());
            send_all(out);
            if (out.count > 0) publisher.publish(core);
            malt::node::ParamRequest req;
            if (core.take_param_request(req)) worker.submit(req);
            continue;
          }
          std::fprintf(stderr, "malt-can-node: %s; reconnecting\n",
                       rr == malt::can::ReadResult::bus_off ? "bus-off" : error.c_str());
          core.set_bus_fault(true);
          ::epoll_ctl(ep, EPOLL_CTL_DEL, bus.fd(), nullptr);
          bus.close();
          next_attempt = monotonic_us() + static_cast<Micros>(backoff * 1e6);
          break;
        }
      }
    }
  }
  const malt::node::Counters& c = core.counters();
  if (stats)
    std::printf("frames_in=%u depth_ok=%u forces_out=%u crc_errors=%u sequence_errors=%u lost_frames=%u "
                "dlc_errors=%u range_errors=%u timeouts=%u param_accepted=%u param_rejected=%u param_set=%u "
                "measured_ok=%u measured_unpaired=%u soil_estimates_out=%u\n",
                c.frames_in, c.depth_ok, c.forces_out, c.crc_errors, c.sequence_errors, c.lost_frames, c.dlc_errors,
                c.range_errors, c.timeouts, c.param_accepted, c.param_rejected, core.param_set_id(), c.measured_ok,
                c.measured_unpaired, c.soil_estimates_out);
  std::fprintf(stderr, "malt-can-node: stopped\n");
  return 0;
}
