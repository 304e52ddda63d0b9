#include "trispace/udp/udp_robot.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <sstream>
#include <thread>
#include <vector>

#include "trispace/online/realtime.hpp"
#include "trispace/online/feedback_queue.hpp"
#include "trispace/online/triple_buffer.hpp"
#include "trispace/udp/udp_wire.hpp"
#include "udp_socket.hpp"

namespace trispace {

using namespace udp;

struct UdpRobot::Impl {
  Impl(const Model& m, const UdpRobotSettings& s)
      : model(m), settings(s), identity(identityOf(m)), feedback(m, 512), commands(Command(m)),
        inBuffer(kMaxDatagram), outBuffer(maxDatagramBytes(identity)) {}
  const Model& model;
  UdpRobotSettings settings;
  Identity identity;
  int fd = -1;
  sockaddr_in peer{};
  FeedbackQueue feedback;  // receive thread -> loop, every sample in order
  TripleBuffer<Command> commands;  // loop -> sender thread, the newest command
  std::atomic<bool> stopping{false};
  std::thread receiver, sender;
  std::vector<std::uint8_t> inBuffer, outBuffer;  // one per thread, sized once

  SequenceFilter order;  // the receive thread's
  // Counters, written by one thread each, read by stats() and send().
  DropCounters drops;
  std::atomic<long long> commandsSuperseded{0};  // published by the loop before the sender took the one before
  std::atomic<long long> received{0}, samples{0}, heartbeats{0}, commandsSent{0}, heartbeatsSent{0}, safeStopsSent{0},
      sendErrors{0};
  std::atomic<bool> robotAccepting{true}, robotHeld{false}, robotStopped{false}, sendFailing{false};
  std::atomic<std::uint32_t> wrongId{0};
  std::atomic<int> wrongCables{0}, wrongJoints{0};

  void receiveLoop() {
    while (!stopping.load(std::memory_order_relaxed)) {
      const ssize_t n = recv(fd, inBuffer.data(), inBuffer.size(), 0);
      if (n < 0) continue;  // the read timed out (to look at `stopping`) or a signal came
      const Seconds arrival = monotonicNow();
      received.fetch_add(1, std::memory_order_relaxed);
      Header h;
      const DecodeStatus status = decode(inBuffer.data(), static_cast<std::size_t>(n), identity, h);
      if (status != DecodeStatus::Ok) {
        drops.count(status);
        if (status == DecodeStatus::WrongModel) {
          wrongId.store(h.identity.modelId);
          wrongCables.store(h.identity.cables);
          wrongJoints.store(h.identity.joints);
        }
        continue;
      }
      if (!order.admit(h, drops)) continue;
      switch (h.type) {
        case MessageType::Sample: {
          Feedback* slot = feedback.claim();
          if (!slot) continue;  // the loop has not read the last 512: dropped and counted by the ring
          readSample(h, inBuffer.data(), *slot);
          const double stamp = fromNs(h.stampNs);
          slot->sourceStamp = stamp;
          slot->stamp = stamp > 0.0 ? stamp : arrival;  // no stamp: the raw arrival, converted in next()
          slot->arrival = arrival;
          slot->activeStamp = model.p > 0 ? slot->stamp : kNoTime;  // read with the lengths, in one datagram
          slot->sequence = h.sequence;
          feedback.commit();
          samples.fetch_add(1, std::memory_order_relaxed);
          break;
        }
        case MessageType::Heartbeat:
          robotAccepting.store((h.flags & kHeartbeatAccepting) != 0);
          robotHeld.store((h.flags & kHeartbeatHeld) != 0);
          heartbeats.fetch_add(1, std::memory_order_relaxed);
          break;
        case MessageType::SafeStop: robotStopped.store((h.flags & kSafeStopOn) != 0); break;
        case MessageType::Command: drops.count(DecodeStatus::UnknownType); break;  // not ours to take
      }
    }
  }

  void transmit(std::size_t size, std::atomic<long long>& counter) {
    const ssize_t sent = sendto(fd, outBuffer.data(), size, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
    if (sent == static_cast<ssize_t>(size)) {
      counter.fetch_add(1, std::memory_order_relaxed);
      sendFailing.store(false);
    } else {
      sendErrors.fetch_add(1, std::memory_order_relaxed);
      // A full send buffer is a lost packet; a network that refuses the address is a link down.
      sendFailing.store(!(errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS || errno == EINTR));
    }
  }

  // Polls for commands (the loop's thread is never asked to wake this one), sends a heartbeat every
  // heartbeatPeriod carrying the safe stop's state, and the safe stop itself when it changes. The
  // last command (the hold, at the end) is sent before it returns.
  void sendLoop() {
    std::uint64_t sequence = 0;
    bool hold = false;
    Seconds nextHeartbeat = monotonicNow();
    for (;;) {
      const bool lastRound = stopping.load();
      if (commands.update()) {
        const Command& c = commands.readSlot();
        if (c.hold != hold) {
          hold = c.hold;
          transmit(writeSafeStop(outBuffer.data(), ++sequence, monotonicNs(), identity, hold), safeStopsSent);
        }
        transmit(writeCommand(outBuffer.data(), ++sequence, monotonicNs(), identity, c), commandsSent);
      }
      const Seconds now = monotonicNow();
      if (now >= nextHeartbeat) {
        transmit(writeHeartbeat(outBuffer.data(), ++sequence, monotonicNs(), identity, hold ? kHeartbeatSafeStop : 0),
                 heartbeatsSent);
        nextHeartbeat = now + settings.heartbeatPeriod;
      }
      if (lastRound) return;
      sleepUntil(monotonicNow() + settings.publishPoll);
    }
  }
};

UdpRobot::UdpRobot(const Model& model, const UdpRobotSettings& settings)
    : impl_(std::make_unique<Impl>(model, settings)) {
  Impl& s = *impl_;
  s.peer = resolveEndpoint(settings.peer, "--peer");
  s.fd = openSocket(settings.listenPort, 0.05, "--listen");
  s.receiver = std::thread([this] { impl_->receiveLoop(); });
  s.sender = std::thread([this] { impl_->sendLoop(); });
  const Seconds until = monotonicNow() + settings.connectTimeout;
  while (s.received.load() == 0 && monotonicNow() < until) sleepUntil(monotonicNow() + 0.01);
}

UdpRobot::~UdpRobot() {
  Impl& s = *impl_;
  s.stopping = true;
  if (s.sender.joinable()) s.sender.join();  // the last command (a hold) is sent first
  if (s.receiver.joinable()) s.receiver.join();
  if (s.fd >= 0) close(s.fd);
}

bool UdpRobot::next(Feedback& out) noexcept { return impl_->feedback.next(out); }

SendStatus UdpRobot::send(const Command& c) noexcept {
  Impl& s = *impl_;
  // Sent whatever the status: the runner stops on anything but Sent, and its hold must still go out.
  s.commands.writeSlot() = c;
  if (s.commands.publish()) s.commandsSuperseded.fetch_add(1, std::memory_order_relaxed);
  if (s.sendFailing.load(std::memory_order_relaxed)) return SendStatus::Disconnected;
  if (!s.robotAccepting.load(std::memory_order_relaxed) || s.robotStopped.load(std::memory_order_relaxed))
    return SendStatus::NoReceiver;
  return SendStatus::Sent;
}

void UdpRobot::setClockOrigin(Seconds monotonicOrigin) noexcept { impl_->feedback.restart(monotonicOrigin); }

UdpStats UdpRobot::stats() const {
  const Impl& s = *impl_;
  UdpStats t;
  t.received = s.received.load();
  t.samples = s.samples.load();
  t.corrupt = s.drops.corrupt.load();
  t.wrongVersion = s.drops.wrongVersion.load();
  t.wrongModel = s.drops.wrongModel.load();
  t.duplicates = s.drops.duplicates.load();
  t.reordered = s.drops.reordered.load();
  t.ringFull = s.feedback.dropped();
  t.heartbeats = s.heartbeats.load();
  t.commandsSent = s.commandsSent.load();
  t.commandsSuperseded = s.commandsSuperseded.load();
  t.heartbeatsSent = s.heartbeatsSent.load();
  t.safeStopsSent = s.safeStopsSent.load();
  t.sendErrors = s.sendErrors.load();
  t.robotAccepting = s.robotAccepting.load();
  t.robotHeld = s.robotHeld.load();
  t.modelId = s.identity.modelId;
  if (t.wrongModel > 0) {
    std::ostringstream why;
    why << "model id 0x" << std::hex << s.wrongId.load() << std::dec << ", " << s.wrongCables.load() << " cables, "
        << s.wrongJoints.load() << " joints";
    t.lastWrongModel = why.str();
  }
  return t;
}

}  // namespace trispace
