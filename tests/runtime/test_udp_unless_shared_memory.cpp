// UdpUnlessSharedMemoryTransport: UDP serves only the remote endpoints that shared memory does
// not. The selection on a real LocatorSelector (against Fast DDS's own UDPv4 transport, which
// takes every UDP locator; discovery's endpoints and a port's successor kept on UDP); samples from another process by
// shared memory alone; a UDP-only reader still served by UDP. (In this small pairing Fast DDS 2.9.1 itself sends no
// duplicates; in the running system it does for some readers: Bringup.PegArrayRunThroughRealProcesses
// counts the HAL's UDP datagrams.)
#include "snake_dc/runtime/udp_unless_shared_memory.hpp"

#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/rtps/common/LocatorSelector.hpp>

#include <atomic>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "../helpers/test_support.hpp"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "std_msgs/msg/StringPubSubTypes.h"

using namespace snake_dc::runtime;
namespace rtps = eprosima::fastrtps::rtps;
namespace transport = eprosima::fastdds::rtps;

namespace {

rtps::Locator_t udp_locator(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, "127.0.0.1");
  l.port = port;
  return l;
}

rtps::Locator_t shm_locator(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_SHM;
  l.port = port;
  l.address[0] = 'U';
  return l;
}

struct Endpoint {
  explicit Endpoint(std::uint8_t id, std::vector<rtps::Locator_t> unicast) : entry(4, 4) {
    entry.remote_guid.guidPrefix.value[0] = id;
    entry.remote_guid.entityId = rtps::EntityId_t(0x104);  // a user reader (kind 0x04)
    for (const auto& l : unicast) entry.unicast.push_back(l);
  }
  rtps::LocatorSelectorEntry entry;
};

// The selected unicast locators' ports of `endpoint`, after `select` ran on a selector of all.
std::vector<std::uint32_t> selected_ports(const Endpoint& endpoint) {
  std::vector<std::uint32_t> ports;
  for (size_t i : endpoint.entry.state.unicast) ports.push_back(endpoint.entry.unicast[i].port);
  return ports;
}

}  // namespace

TEST(UdpUnlessSharedMemory, UdpSelectsOnlyTheEndpointsWithoutASharedMemoryLocator) {
  auto udp = std::make_shared<transport::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  UdpUnlessSharedMemoryDescriptor descriptor(udp);
  std::unique_ptr<transport::TransportInterface> ours(descriptor.create_transport());
  std::unique_ptr<transport::TransportInterface> plain(udp->create_transport());
  ASSERT_TRUE(ours->init());
  ASSERT_TRUE(plain->init());

  Endpoint same_host(1, {udp_locator(7415), shm_locator(7415)});  // a Fast DDS reader with shared memory
  Endpoint udp_only(2, {udp_locator(7417)});                      // snakectl, Cyclone DDS
  Endpoint disabled(3, {udp_locator(7419)});                      // not a destination of this message
  rtps::LocatorSelector selector(eprosima::fastrtps::ResourceLimitedContainerConfig::fixed_size_configuration(3));
  for (auto* e : {&same_host, &udp_only, &disabled}) selector.add_entry(&e->entry);
  selector.reset(true);
  disabled.entry.enable(false);

  selector.selection_start();
  ours->select_locators(selector);
  EXPECT_TRUE(selected_ports(same_host).empty());
  EXPECT_EQ(selected_ports(udp_only), std::vector<std::uint32_t>{7417});
  EXPECT_TRUE(selected_ports(disabled).empty());
  EXPECT_EQ(selector.selected_size(), 1u);
  // The endpoints it left out are enabled again (for the shared-memory transport's turn), the
  // disabled one stays disabled.
  EXPECT_TRUE(same_host.entry.enabled);
  EXPECT_TRUE(udp_only.entry.enabled);
  EXPECT_FALSE(disabled.entry.enabled);

  // Fast DDS's own UDPv4 transport sends to the same-host reader as well: the duplicate left out.
  selector.selection_start();
  plain->select_locators(selector);
  EXPECT_EQ(selected_ports(same_host), std::vector<std::uint32_t>{7415});
  EXPECT_EQ(selected_ports(udp_only), std::vector<std::uint32_t>{7417});
}

TEST(UdpUnlessSharedMemory, DiscoveryAndAParticipantThatTookOverASharedMemoryPortKeepUdp) {
  auto udp = std::make_shared<transport::UDPv4TransportDescriptor>();
  UdpUnlessSharedMemoryDescriptor descriptor(udp);
  std::unique_ptr<transport::TransportInterface> ours(descriptor.create_transport());
  ASSERT_TRUE(ours->init());
  const auto select = [&](std::vector<Endpoint*> endpoints) {
    rtps::LocatorSelector selector(eprosima::fastrtps::ResourceLimitedContainerConfig::fixed_size_configuration(4));
    for (auto* e : endpoints) selector.add_entry(&e->entry);
    selector.reset(true);
    selector.selection_start();
    ours->select_locators(selector);
  };
  Endpoint first(1, {udp_locator(7415), shm_locator(7415)});
  Endpoint sedp(1, {udp_locator(7414), shm_locator(7414)});
  sedp.entry.remote_guid.entityId = rtps::c_EntityId_SEDPSubReader;  // builtin (kind 0xC7)
  select({&first, &sedp});
  EXPECT_TRUE(selected_ports(first).empty());
  EXPECT_EQ(selected_ports(sedp), std::vector<std::uint32_t>{7414});
  // The first participant died; a new one (another GUID prefix) opened the same port.
  Endpoint successor(9, {udp_locator(7415), shm_locator(7415)});
  select({&successor});
  EXPECT_EQ(selected_ports(successor), std::vector<std::uint32_t>{7415});
  select({&successor});  // and stays on UDP
  EXPECT_EQ(selected_ports(successor), std::vector<std::uint32_t>{7415});
  Endpoint other(5, {udp_locator(7417), shm_locator(7417)});  // a port nobody had: shared memory
  select({&other, &successor});
  EXPECT_TRUE(selected_ports(other).empty());
  EXPECT_EQ(selected_ports(successor), std::vector<std::uint32_t>{7415});
}

TEST(UdpUnlessSharedMemory, SamplesFromAnotherProcessOnThisHostComeByItAloneNotAlsoByUdp) {
  // min_period_publisher: the default profile, its own process (in one process Fast DDS delivers
  // intra-process), about 1000 Clock samples in 1.05 s to the two readers here.
  const std::string topic = "rt/" + snake_dc::test::fresh("udp_unless_shm");
  DdsParticipant readers(snake_dc::test::fresh("udp_unless_shm_readers"));
  snake_dc::test::ChildProcess writer({snake_dc::test::built("min_period_publisher"), topic});
  // The readers made after the participants discovered each other, as a component's on configure.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  std::atomic<int> first{0}, second{0};
  using Clock = rosgraph_msgs::msg::ClockPubSubType;
  Subscription<Clock> a(readers, topic, QosProfile::reliable_default(), [&](const auto&, const auto&) { ++first; });
  Subscription<Clock> b(readers, topic, QosProfile::sensor_data(), [&](const auto&, const auto&) { ++second; });
  const std::uint64_t before = readers.udp_datagrams_received();
  ASSERT_EQ(writer.wait(std::chrono::milliseconds(60000)), 0) << writer.output();
  int sent = 0;
  unsigned long long refused = 0;
  ASSERT_EQ(std::sscanf(writer.output().c_str(), "sent %d refused %llu", &sent, &refused), 2) << writer.output();
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return first.load() == sent && second.load() == sent; }));
  ASSERT_GT(sent, 500);
  // By UDP only discovery: the writer's and any other participant's announcements on this domain
  // (every 0.5 s each; a demo beside the test adds its own).
  EXPECT_LT(readers.udp_datagrams_received() - before, static_cast<std::uint64_t>(sent / 10)) << "sent " << sent;
}

TEST(UdpUnlessSharedMemory, AReaderWithoutSharedMemoryStillGetsEverySampleByUdp) {
  // In one process with intra-process delivery off: the samples must go by a transport, and the
  // reader's participant has UDP only (snakectl's profile).
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
  const std::string topic = "rt/" + snake_dc::test::fresh("udp_unless_shm_udp");
  ParticipantOptions udp_only;
  udp_only.shared_memory = false;
  DdsParticipant reader_side(snake_dc::test::fresh("udp_unless_shm_udp_reader"), udp_only);
  DdsParticipant writer_side(snake_dc::test::fresh("udp_unless_shm_writer"));
  std::atomic<int> received{0};
  Subscription<std_msgs::msg::StringPubSubType> sub(reader_side, topic, QosProfile::reliable_default(),
                                                    [&](const std_msgs::msg::String&, const auto&) { ++received; });
  Publisher<std_msgs::msg::StringPubSubType> pub(writer_side, topic, QosProfile::reliable_default());
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return pub.matched() == 1 && sub.matched() == 1; }));
  std_msgs::msg::String message;
  message.data("sample");
  const int samples = 200;
  for (int i = 0; i < samples; ++i) {
    pub.publish(message);
    // Reliable, depth 10: one at a time, so none is replaced before it is acknowledged.
    ASSERT_TRUE(snake_dc::test::wait_until([&] { return received.load() > i; })) << "sample " << i;
  }
  EXPECT_EQ(received.load(), samples);
  EXPECT_GT(writer_side.udp_datagrams_received(), 0u);  // the reader's acknowledgements came by UDP
}
