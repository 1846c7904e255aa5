// The rmw_fastrtps way, on Fast DDS: the three real component processes are found in
// ros_discovery_info with the GUIDs Fast DDS discovery reports for their endpoints, and a
// client relating replies by sample identity lists, describes, gets and sets parameters
// (one by one and atomically) and drives the lifecycle.
#include <gtest/gtest.h>
#include <signal.h>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "../helpers/test_support.hpp"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "rcl_interfaces/msg/ParameterEventPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterType.h"
#include "rcl_interfaces/srv/DescribeParametersPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypesPubSubTypes.h"
#include "rcl_interfaces/srv/GetParametersPubSubTypes.h"
#include "rcl_interfaces/srv/ListParametersPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomicallyPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersPubSubTypes.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "snake_dc/runtime/parameter_services.hpp"
#include "snake_dc/runtime/ros_discovery_info.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/subscription.hpp"

using namespace snake_dc::runtime;
using namespace snake_dc::test;
using std::chrono::milliseconds;
namespace rm = rcl_interfaces::msg;
namespace rs = rcl_interfaces::srv;
namespace rtps = eprosima::fastrtps::rtps;
namespace pt = rcl_interfaces::msg::ParameterType_Constants;

namespace {

// Endpoint GUIDs by DDS topic, as Fast DDS discovery reports them.
class EndpointDiscovery : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    writers_.emplace(info.info.topicName().to_string(), info.info.guid());
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    readers_.emplace(info.info.topicName().to_string(), info.info.guid());
  }
  std::vector<rtps::GUID_t> of(const std::string& topic, bool writer) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<rtps::GUID_t> out;
    for (auto [it, end] = (writer ? writers_ : readers_).equal_range(topic); it != end; ++it) out.push_back(it->second);
    return out;
  }

 private:
  std::mutex mutex_;
  std::multimap<std::string, rtps::GUID_t> writers_, readers_;
};

struct Node {
  rtps::GuidPrefix_t participant;
  std::set<rtps::GUID_t> readers, writers;
};

rm::Parameter parameter(const std::string& name, const ParameterValue& value) {
  rm::Parameter p;
  p.name(name);
  p.value(to_msg(value));
  return p;
}

}  // namespace

class FastrtpsClient : public ::testing::Test {
 protected:
  void start(const std::string& executable, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{built(executable), "--namespace", ns_};
    argv.insert(argv.end(), extra.begin(), extra.end());
    processes_.push_back(std::make_unique<ChildProcess>(argv));
    ASSERT_TRUE(processes_.back()->started());
  }
  void TearDown() override {
    for (auto& p : processes_) p->signal(SIGTERM);
    for (auto& p : processes_) EXPECT_EQ(p->wait(milliseconds(10000)), 0) << p->output();
  }
  // Whether ros_discovery_info lists `name` with every endpoint its participant has on each topic.
  bool lists(const std::string& name, const std::vector<std::pair<std::string, bool>>& topics) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = nodes_.find(name);
    if (it == nodes_.end()) return false;
    for (const auto& [topic, writer] : topics) {  // the node's participant's endpoints, all listed
      bool any = false;
      for (const auto& g : discovery_.of(topic, writer)) {
        if (g.guidPrefix != it->second.participant) continue;
        if (!(writer ? it->second.writers : it->second.readers).count(g)) return false;
        any = true;
      }
      if (!any) return false;
    }
    return true;
  }
  template <class Req, class Rep>
  std::optional<typename Rep::type> call(const std::string& service, const typename Req::type& request) {
    ServiceClient<Req, Rep> client(participant_, ns_ + "/controller/" + service);
    if (!client.wait_for_service(milliseconds(10000))) return std::nullopt;
    return client.call(request, milliseconds(15000));
  }
  std::optional<ParameterValue> get(const std::string& name) {
    rs::GetParameters_Request request;
    request.names({name});
    auto reply =
        call<rs::GetParameters_RequestPubSubType, rs::GetParameters_ResponsePubSubType>("get_parameters", request);
    if (!reply || reply->values().size() != 1) return std::nullopt;
    return from_msg(reply->values()[0]);
  }
  bool transition(std::uint8_t id) {
    lifecycle_msgs::srv::ChangeState_Request request;
    request.transition().id(id);
    auto reply =
        call<lifecycle_msgs::srv::ChangeState_RequestPubSubType, lifecycle_msgs::srv::ChangeState_ResponsePubSubType>(
            "change_state", request);
    return reply && reply->success();
  }

  const std::string ns_ = unique("/fastrtps");
  std::vector<std::unique_ptr<ChildProcess>> processes_;
  EndpointDiscovery discovery_;
  // UDP only, as snakectl: a shared-memory port reused right after the previous test's processes
  // exited can stall discovery for seconds (Fast DDS 2.9; dds_participant.hpp).
  DdsParticipant participant_{unique("fastrtps_client"),
                              ParticipantOptions{domain_id_from_environment(), false, &discovery_}};
  std::mutex mutex_;
  std::map<std::string, Node> nodes_;  // by name, in ns_
  Subscription<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType> discovery_info_{
      participant_, kRosDiscoveryInfoTopic, QosProfile{true, true, 100},
      [this](const rmw_dds_common::msg::ParticipantEntitiesInfo& info, const auto&) {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& n : info.node_entities_info_seq()) {
          if (n.node_namespace().to_string() != ns_) continue;
          Node node{to_guid(info.gid()).guidPrefix, {}, {}};
          for (const auto& g : n.reader_gid_seq()) node.readers.insert(to_guid(g));
          for (const auto& g : n.writer_gid_seq()) node.writers.insert(to_guid(g));
          nodes_[n.node_name().to_string()] = node;
        }
      }};
};

TEST_F(FastrtpsClient, FindsEveryComponentNodeWithItsEndpoints) {
  start("snake_controller");
  start("snake_hal");
  start("snake_sim");
  for (const std::string name : {"controller", "hal", "sim"}) {
    const std::string fqn = ns_ + "/" + name;
    EXPECT_TRUE(wait_until(
        [&] {
          return lists(name, {{"rt" + fqn + "/transition_event", true},
                              {"rq" + fqn + "/get_stateRequest", false},
                              {"rr" + fqn + "/get_stateReply", true},
                              {"rq" + fqn + "/set_parametersRequest", false},
                              {"rr" + fqn + "/describe_parametersReply", true},
                              {"rt/parameter_events", true}});
        },
        milliseconds(15000)))
        << name;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(nodes_.size(), 3u);
  // Three processes, three participants.
  EXPECT_NE(nodes_["controller"].participant, nodes_["hal"].participant);
  EXPECT_NE(nodes_["hal"].participant, nodes_["sim"].participant);
}

TEST_F(FastrtpsClient, ParametersAndLifecycleByRelatedSampleIdentity) {
  start("snake_controller", {"-p", "friction_calibration:=none"});
  std::vector<rm::ParameterEvent> events;
  std::mutex events_mutex;
  Subscription<rm::ParameterEventPubSubType> event_sub(participant_, topic_to_dds("/parameter_events"),
                                                       QosProfile{true, false, 1000},
                                                       [&](const rm::ParameterEvent& e, const auto&) {
                                                         std::lock_guard<std::mutex> lock(events_mutex);
                                                         if (e.node() == ns_ + "/controller") events.push_back(e);
                                                       });

  rs::ListParameters_Request list_request;
  list_request.prefixes({"lateral"});
  list_request.depth(1);
  auto listed = call<rs::ListParameters_RequestPubSubType, rs::ListParameters_ResponsePubSubType>("list_parameters",
                                                                                                  list_request);
  ASSERT_TRUE(listed);
  EXPECT_EQ(listed->result().prefixes(), std::vector<std::string>{"lateral"});
  EXPECT_EQ(listed->result().names().size(), 15u);  // declare_plane's 15, none deeper

  rs::GetParameterTypes_Request types_request;
  types_request.names({"module_count", "strategy", "nope"});
  auto types = call<rs::GetParameterTypes_RequestPubSubType, rs::GetParameterTypes_ResponsePubSubType>(
      "get_parameter_types", types_request);
  ASSERT_TRUE(types);
  EXPECT_EQ(types->types(),
            (std::vector<std::uint8_t>{pt::PARAMETER_INTEGER, pt::PARAMETER_STRING, pt::PARAMETER_NOT_SET}));

  // Atomic: one bad change, nothing applied.
  rs::SetParametersAtomically_Request atomic;
  atomic.parameters({parameter("lateral.mass", 2.0), parameter("module_count", std::int64_t{1})});
  auto refused = call<rs::SetParametersAtomically_RequestPubSubType, rs::SetParametersAtomically_ResponsePubSubType>(
      "set_parameters_atomically", atomic);
  ASSERT_TRUE(refused);
  EXPECT_FALSE(refused->result().successful());
  EXPECT_EQ(refused->result().reason(), "parameter 'module_count': expected an integer in [2.0, 256.0], got 1");
  EXPECT_NE(get("lateral.mass"), ParameterValue{2.0});
  atomic.parameters({parameter("lateral.mass", 2.0), parameter("module_count", std::int64_t{12})});
  auto taken = call<rs::SetParametersAtomically_RequestPubSubType, rs::SetParametersAtomically_ResponsePubSubType>(
      "set_parameters_atomically", atomic);
  ASSERT_TRUE(taken && taken->result().successful()) << (taken ? taken->result().reason() : "no reply");
  EXPECT_EQ(get("lateral.mass"), ParameterValue{2.0});

  // Configure reads them: the controller has 12 modules now.
  ASSERT_TRUE(transition(1));
  ASSERT_TRUE(transition(3));
  EXPECT_EQ(get("module_count"), ParameterValue{std::int64_t{12}});

  // Active: one by one, each with its own result.
  rs::SetParameters_Request set;
  set.parameters({parameter("lateral.temporal_frequency", 2.5), parameter("module_count", std::int64_t{16}),
                  parameter("strategy", std::string("pdc"))});
  auto results = call<rs::SetParameters_RequestPubSubType, rs::SetParameters_ResponsePubSubType>("set_parameters", set);
  ASSERT_TRUE(results);
  ASSERT_EQ(results->results().size(), 3u);
  EXPECT_TRUE(results->results()[0].successful()) << results->results()[0].reason();
  EXPECT_FALSE(results->results()[1].successful());
  EXPECT_EQ(results->results()[1].reason(),
            "parameter 'module_count' is read-only while the node is active: it is read at configure (set it while "
            "unconfigured)");
  EXPECT_TRUE(results->results()[2].successful());
  EXPECT_EQ(get("lateral.temporal_frequency"), ParameterValue{2.5});
  EXPECT_EQ(get("strategy"), ParameterValue{std::string("pdc")});

  rs::DescribeParameters_Request describe;
  describe.names({"lateral.mass", "lateral.amplitude"});
  auto described = call<rs::DescribeParameters_RequestPubSubType, rs::DescribeParameters_ResponsePubSubType>(
      "describe_parameters", describe);
  ASSERT_TRUE(described && described->descriptors().size() == 2);
  EXPECT_TRUE(described->descriptors()[0].read_only());  // active, read at configure
  EXPECT_FALSE(described->descriptors()[1].read_only());

  // /parameter_events: the two successful sets, as changed_parameters.
  ASSERT_TRUE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(events_mutex);
        return events.size() >= 2;
      },
      milliseconds(5000)));
  std::lock_guard<std::mutex> lock(events_mutex);
  std::vector<std::string> changed;
  for (const auto& e : events)
    for (const auto& p : e.changed_parameters()) changed.push_back(p.name());
  EXPECT_EQ(changed,
            (std::vector<std::string>{"lateral.mass", "module_count", "lateral.temporal_frequency", "strategy"}));
}
