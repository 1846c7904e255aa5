#pragma once
/// UDPv4 for the endpoints shared memory cannot reach: a Fast DDS chaining transport over UDPv4
/// whose locator selection leaves out every remote endpoint that announces a shared-memory
/// locator, so a sample to a reader on this host goes once, by shared memory.
///
/// Why: Fast DDS 2.9.1 keeps both the shared-memory and the UDP locators of a same-host reader
/// and its shared-memory and UDP transports each select their own, so every sample went twice
/// (gdb on the simulator: SharedMemTransport::send and UDPTransportInterface::send to the HAL's
/// port 7415 2001 times each in 8 s), and the loopback UDP send, whose receive path the kernel
/// runs in the sender's thread, sat on the lockstep loop's path (docs/performance.md).
/// Endpoints without a shared-memory locator (snakectl's UDP-only participants, other vendors,
/// initial peers) are served by UDP as before, and so are two kinds that shared memory may fail:
/// discovery's own endpoints (a few messages a second), and every endpoint of a participant that
/// took over the shared-memory port of an earlier one (a component respawned after kill -9: this
/// process's shared-memory transport keeps writing into the dead one's queue until it fills,
/// about a second). Use it only beside a SharedMemTransportDescriptor in the same participant:
/// discovery keeps a peer's shared-memory locators only when this participant has that transport
/// and the peer is on this host.

#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <set>

namespace snake_dc::runtime {

/// Creates UdpUnlessSharedMemoryTransport over `udp`; counts what it receives in `datagrams_received`.
struct UdpUnlessSharedMemoryDescriptor : eprosima::fastdds::rtps::ChainingTransportDescriptor {
  explicit UdpUnlessSharedMemoryDescriptor(std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> udp);
  eprosima::fastdds::rtps::TransportInterface* create_transport() const override;
  /// UDP datagrams received by every transport made from this descriptor (shared with them).
  std::shared_ptr<std::atomic<std::uint64_t>> datagrams_received = std::make_shared<std::atomic<std::uint64_t>>(0);
};

/// The transport (see the file comment); every other call goes to the UDPv4 transport unchanged.
class UdpUnlessSharedMemoryTransport : public eprosima::fastdds::rtps::ChainingTransport {
 public:
  explicit UdpUnlessSharedMemoryTransport(const UdpUnlessSharedMemoryDescriptor& descriptor);

  /// UDP's selection for the endpoints shared memory does not serve (see the file comment).
  void select_locators(eprosima::fastrtps::rtps::LocatorSelector& selector) const override;

  bool send(eprosima::fastrtps::rtps::SenderResource* low_sender_resource,
            const eprosima::fastrtps::rtps::octet* send_buffer, std::uint32_t send_buffer_size,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_begin,
            eprosima::fastrtps::rtps::LocatorsIterator* destination_locators_end,
            const std::chrono::steady_clock::time_point& timeout) override;

  /// The UDPv4 descriptor: what Fast DDS reads of a transport's configuration is UDP's.
  eprosima::fastdds::rtps::TransportDescriptorInterface* get_configuration() override {
    return low_level_transport_->get_configuration();
  }

  void receive(eprosima::fastdds::rtps::TransportReceiverInterface* next_receiver,
               const eprosima::fastrtps::rtps::octet* receive_buffer, std::uint32_t receive_buffer_size,
               const eprosima::fastrtps::rtps::Locator_t& local_locator,
               const eprosima::fastrtps::rtps::Locator_t& remote_locator) override;

 private:
  /// Whether shared memory alone serves `entry` (updates the port table; call under mutex_).
  bool reached_by_shared_memory(const eprosima::fastrtps::rtps::LocatorSelectorEntry& entry) const;

  std::shared_ptr<std::atomic<std::uint64_t>> datagrams_received_;
  mutable std::mutex mutex_;
  /// Shared-memory port -> the participant last seen on it.
  mutable std::map<std::uint32_t, eprosima::fastrtps::rtps::GuidPrefix_t> shared_memory_port_owners_;
  /// Participants that took over another's port: UDP as well, for as long as this process runs.
  mutable std::set<eprosima::fastrtps::rtps::GuidPrefix_t> port_successors_;
};

}  // namespace snake_dc::runtime
