#include "snake_dc/runtime/udp_unless_shared_memory.hpp"

#include "snake_dc/runtime/thread_handover.hpp"

#include <fastdds/rtps/network/SenderResource.h>
#include <fastdds/rtps/transport/TransportReceiverInterface.h>
#include <fastdds/rtps/common/LocatorSelector.hpp>

#include <vector>

namespace snake_dc::runtime {

namespace rtps = eprosima::fastrtps::rtps;
namespace transport = eprosima::fastdds::rtps;

UdpUnlessSharedMemoryDescriptor::UdpUnlessSharedMemoryDescriptor(
    std::shared_ptr<transport::TransportDescriptorInterface> udp)
    : transport::ChainingTransportDescriptor(std::move(udp)) {}

transport::TransportInterface* UdpUnlessSharedMemoryDescriptor::create_transport() const {
  return new UdpUnlessSharedMemoryTransport(*this);
}

UdpUnlessSharedMemoryTransport::UdpUnlessSharedMemoryTransport(const UdpUnlessSharedMemoryDescriptor& descriptor)
    : transport::ChainingTransport(descriptor), datagrams_received_(descriptor.datagrams_received) {
  runtime::handed_over(this);  // Fast DDS's threads (already running) select and receive through it
}

namespace {
// Discovery's own endpoints (SPDP, SEDP, liveliness): entity kinds 0xC0-0xC7 (RTPS 9.3.1.2).
bool is_builtin(const rtps::LocatorSelectorEntry& entry) {
  return (entry.remote_guid.entityId.value[3] & 0xC0) == 0xC0;
}
}  // namespace

bool UdpUnlessSharedMemoryTransport::reached_by_shared_memory(const rtps::LocatorSelectorEntry& entry) const {
  if (is_builtin(entry)) return false;
  bool announces = false;
  for (const auto& locator : entry.unicast) {
    if (locator.kind != LOCATOR_KIND_SHM) continue;
    announces = true;
    const auto [owner, first] = shared_memory_port_owners_.emplace(locator.port, entry.remote_guid.guidPrefix);
    if (!first && owner->second != entry.remote_guid.guidPrefix) {
      // Another participant had this port: this process's shared-memory transport may still write
      // into the old one's queue, which nobody reads (Fast DDS regenerates it only once it fills).
      owner->second = entry.remote_guid.guidPrefix;
      port_successors_.insert(entry.remote_guid.guidPrefix);
    }
  }
  return announces && port_successors_.count(entry.remote_guid.guidPrefix) == 0;
}

void UdpUnlessSharedMemoryTransport::select_locators(rtps::LocatorSelector& selector) const {
  runtime::taken_over(this);
  // The UDP transport's own selection (its multicast rules included) on the other endpoints: it
  // starts with LocatorSelector::transport_starts(), which processes the enabled entries only, so
  // the shared-memory ones are disabled for the call and enabled again after it. The selector is
  // the writer's or reader's, used under its lock; the port table is this transport's, shared by
  // every writer and reader of the participant.
  std::vector<rtps::LocatorSelectorEntry*> left_to_shared_memory;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (rtps::LocatorSelectorEntry* entry : selector.transport_starts()) {
      if (entry->enabled && reached_by_shared_memory(*entry)) {
        entry->enabled = false;
        left_to_shared_memory.push_back(entry);
      }
    }
  }
  low_level_transport_->select_locators(selector);
  for (rtps::LocatorSelectorEntry* entry : left_to_shared_memory) entry->enabled = true;
}

bool UdpUnlessSharedMemoryTransport::send(rtps::SenderResource* low_sender_resource, const rtps::octet* send_buffer,
                                          std::uint32_t send_buffer_size,
                                          rtps::LocatorsIterator* destination_locators_begin,
                                          rtps::LocatorsIterator* destination_locators_end,
                                          const std::chrono::steady_clock::time_point& timeout) {
  return low_sender_resource->send(send_buffer, send_buffer_size, destination_locators_begin, destination_locators_end,
                                   timeout);
}

void UdpUnlessSharedMemoryTransport::receive(transport::TransportReceiverInterface* next_receiver,
                                             const rtps::octet* receive_buffer, std::uint32_t receive_buffer_size,
                                             const rtps::Locator_t& local_locator,
                                             const rtps::Locator_t& remote_locator) {
  runtime::taken_over(this);
  datagrams_received_->fetch_add(1, std::memory_order_relaxed);
  next_receiver->OnDataReceived(receive_buffer, receive_buffer_size, local_locator, remote_locator);
}

}  // namespace snake_dc::runtime
