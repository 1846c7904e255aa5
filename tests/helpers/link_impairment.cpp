// link_impairment: a test double for a bad network link, for kernels without sch_netem (this
// project's CI VM has none). Packets that an iptables NFQUEUE rule hands over (e.g. everything
// leaving a namespace through its veth) are dropped, corrupted or held back as netem would:
// loss with probability --loss, one flipped payload byte with probability --corrupt, and a delay
// drawn uniformly from --delay +- --jitter (s), which reorders packets as netem's jitter does.
// Seeded: the same packets get the same fates. Runs until SIGTERM/SIGINT, then prints
// "passed P dropped D corrupted C reordered R" and exits 0.
//   link_impairment --queue N [--loss P] [--corrupt P] [--delay S] [--jitter S] [--seed K]
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <signal.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <queue>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Held {
  Clock::time_point due;
  std::uint32_t id = 0;
  std::uint64_t arrival = 0;            // order of arrival, to count reordering
  std::vector<unsigned char> modified;  // empty: release unchanged
  bool operator>(const Held& o) const { return due > o.due; }
};

struct Impairment {
  double loss = 0.0, corrupt = 0.0, delay = 0.0, jitter = 0.0;
  std::mt19937_64 rng;
  std::priority_queue<Held, std::vector<Held>, std::greater<Held>> held;
  std::uint64_t arrivals = 0, newest_released = 0;
  bool released_any = false;
  std::uint64_t passed = 0, dropped = 0, corrupted = 0, reordered = 0;
};

volatile sig_atomic_t g_stop = 0;

int on_packet(nfq_q_handle* queue, nfgenmsg*, nfq_data* packet, void* data) {
  auto& s = *static_cast<Impairment*>(data);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(packet);
  if (!header) return 0;
  const std::uint32_t id = ntohl(header->packet_id);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(s.rng) < s.loss) {
    ++s.dropped;
    return nfq_set_verdict(queue, id, NF_DROP, 0, nullptr);
  }
  Held h;
  h.id = id;
  h.arrival = s.arrivals++;
  if (unit(s.rng) < s.corrupt) {
    unsigned char* payload = nullptr;
    const int length = nfq_get_payload(packet, &payload);
    constexpr int kHeaders = 28;  // IPv4 (no options) + UDP: flip a byte of what UDP carries
    if (length > kHeaders) {
      h.modified.assign(payload, payload + length);
      std::uniform_int_distribution<int> at(kHeaders, length - 1);
      h.modified[static_cast<std::size_t>(at(s.rng))] ^= 0xff;
      ++s.corrupted;
    }
  }
  const double wait = std::max(0.0, s.delay + s.jitter * (2.0 * unit(s.rng) - 1.0));
  h.due = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
  s.held.push(std::move(h));
  return 0;
}

void release_due(nfq_q_handle* queue, Impairment& s, bool all) {
  const auto now = Clock::now();
  while (!s.held.empty() && (all || s.held.top().due <= now)) {
    const Held& h = s.held.top();
    if (s.released_any && h.arrival < s.newest_released) ++s.reordered;
    if (!s.released_any || h.arrival > s.newest_released) s.newest_released = h.arrival;
    s.released_any = true;
    nfq_set_verdict(queue, h.id, NF_ACCEPT, static_cast<std::uint32_t>(h.modified.size()),
                    h.modified.empty() ? nullptr : h.modified.data());
    ++s.passed;
    s.held.pop();
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"link_impairment: netem-like loss, corruption, delay and reordering on an NFQUEUE"};
  int queue_number = 0;
  std::uint64_t seed = 1;
  Impairment s;
  app.add_option("--queue", queue_number, "NFQUEUE number")->required();
  app.add_option("--loss", s.loss, "probability a packet is dropped")->check(CLI::Range(0.0, 1.0));
  app.add_option("--corrupt", s.corrupt, "probability one payload byte is flipped")->check(CLI::Range(0.0, 1.0));
  app.add_option("--delay", s.delay, "mean delay, s")->check(CLI::Range(0.0, 10.0));
  app.add_option("--jitter", s.jitter, "delay spread (uniform +-), s")->check(CLI::Range(0.0, 10.0));
  app.add_option("--seed", seed, "seed of the packets' fates");
  CLI11_PARSE(app, argc, argv);
  s.rng.seed(seed);

  nfq_handle* handle = nfq_open();
  if (!handle) {
    std::fprintf(stderr, "link_impairment: nfq_open failed (root and nfnetlink_queue needed)\n");
    return 1;
  }
  nfq_q_handle* queue = nfq_create_queue(handle, static_cast<std::uint16_t>(queue_number), &on_packet, &s);
  if (!queue || nfq_set_mode(queue, NFQNL_COPY_PACKET, 0xffff) < 0) {
    std::fprintf(stderr, "link_impairment: cannot bind queue %d\n", queue_number);
    return 1;
  }
  nfq_set_queue_maxlen(queue, 20000);
  signal(SIGTERM, [](int) { g_stop = 1; });
  signal(SIGINT, [](int) { g_stop = 1; });
  std::printf("link_impairment: queue %d ready\n", queue_number);
  std::fflush(stdout);

  const int fd = nfq_fd(handle);
  std::vector<char> buffer(1 << 17);
  while (!g_stop) {
    int timeout_ms = 50;
    if (!s.held.empty()) {
      const auto until = std::chrono::duration_cast<std::chrono::milliseconds>(s.held.top().due - Clock::now()).count();
      timeout_ms = static_cast<int>(std::max<long long>(0, std::min<long long>(until, 50)));
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN)) {
      const auto n = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
      if (n > 0) nfq_handle_packet(handle, buffer.data(), static_cast<int>(n));
    }
    release_due(queue, s, false);
  }
  release_due(queue, s, true);
  nfq_destroy_queue(queue);
  nfq_close(handle);
  std::printf("passed %llu dropped %llu corrupted %llu reordered %llu\n", static_cast<unsigned long long>(s.passed),
              static_cast<unsigned long long>(s.dropped), static_cast<unsigned long long>(s.corrupted),
              static_cast<unsigned long long>(s.reordered));
  return 0;
}
