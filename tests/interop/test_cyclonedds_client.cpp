// A Cyclone DDS client, as a Cyclone-based ROS 2 node sees snake_dc: it finds the controller in
// ros_discovery_info with the GUIDs of its endpoints (checked against Cyclone's own discovery of
// them), lists, gets and sets parameters, hears /parameter_events, and drives the lifecycle, all
// with rmw_cyclonedds' request header. The controller is the real snake_controller process.
#include <gtest/gtest.h>
#include <signal.h>

#include "../helpers/ground_truth_series.hpp"
#include "../helpers/test_support.hpp"
#include "cyclonedds_client.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

using namespace snake_dc::test;
using std::chrono::milliseconds;

namespace {

// The writer and reader GUIDs Cyclone discovered, by DDS topic name.
struct DiscoveredEndpoints {
  std::multimap<std::string, Guid> writers, readers;
  std::map<Guid, Guid> participant_of;  // endpoint GUID -> participant GUID

  void update(dds_entity_t publications, dds_entity_t subscriptions) {
    auto take = [&](dds_entity_t reader, std::multimap<std::string, Guid>& into) {
      take_all<dds_builtintopic_endpoint_t>(reader, [&](const dds_builtintopic_endpoint_t& e) {
        const Guid g = to_guid(e.key.v);
        into.emplace(e.topic_name, g);
        participant_of[g] = to_guid(e.participant_key.v);
      });
    };
    take(publications, writers);
    take(subscriptions, readers);
  }
  std::vector<Guid> of(const std::multimap<std::string, Guid>& m, const std::string& topic) const {
    std::vector<Guid> out;
    for (auto [it, end] = m.equal_range(topic); it != end; ++it) out.push_back(it->second);
    return out;
  }
};

// The latest ros_discovery_info entry of one node.
struct NodeInfo {
  Guid participant{};
  std::set<Guid> readers, writers;
};

std::optional<NodeInfo> find_node(const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& info, const std::string& ns,
                                  const std::string& name) {
  for (std::uint32_t i = 0; i < info.node_entities_info_seq._length; ++i) {
    const auto& node = info.node_entities_info_seq._buffer[i];
    if (ns != node.node_namespace || name != node.node_name) continue;
    NodeInfo out;
    out.participant = to_guid(info.gid.data);
    for (std::uint32_t k = 0; k < node.reader_gid_seq._length; ++k)
      out.readers.insert(to_guid(node.reader_gid_seq._buffer[k].data));
    for (std::uint32_t k = 0; k < node.writer_gid_seq._length; ++k)
      out.writers.insert(to_guid(node.writer_gid_seq._buffer[k].data));
    return out;
  }
  return std::nullopt;
}

char* c_string(const std::string& s) { return dds_string_dup(s.c_str()); }

}  // namespace

class CycloneddsClient : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{built("snake_controller"), "--namespace", ns_, "-p", "friction_calibration:=none"});
    ASSERT_TRUE(controller_->started());
  }
  void TearDown() override {
    controller_->signal(SIGTERM);
    EXPECT_EQ(controller_->wait(milliseconds(10000)), 0) << controller_->output();
  }

  // Reads ros_discovery_info and Cyclone's builtin topics until `ready` holds for the node.
  std::optional<NodeInfo> wait_for_node(const std::function<bool(const NodeInfo&)>& ready,
                                        milliseconds timeout = milliseconds(30000)) {
    std::optional<NodeInfo> latest;
    const bool ok = wait_until(
        [&] {
          take_all<rmw_dds_common_msg_dds__ParticipantEntitiesInfo_>(
              discovery_info_, [&](const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_& info) {
                if (auto n = find_node(info, ns_, "controller")) latest = n;
              });
          endpoints_.update(publications_, subscriptions_);
          return latest && ready(*latest);
        },
        timeout);
    if (!ok) {  // say what was seen
      std::string seen = latest ? "node listed with " + std::to_string(latest->readers.size()) + " readers, " +
                                      std::to_string(latest->writers.size()) + " writers"
                                : "node not in ros_discovery_info";
      seen += "; Cyclone discovered " + std::to_string(endpoints_.writers.size()) + " writers, " +
              std::to_string(endpoints_.readers.size()) + " readers:";
      for (const auto& [topic, g] : endpoints_.writers)
        if (topic.find(ns_) != std::string::npos || topic == "ros_discovery_info") seen += " W " + topic;
      ADD_FAILURE() << seen;
    }
    return ok ? latest : std::nullopt;
  }

  // Whether the node's participant has an endpoint on `topic` and the node lists every one it has
  // (others' endpoints on shared topics such as /parameter_events are not its).
  bool lists(const NodeInfo& node, const std::string& topic, bool writer) const {
    bool any = false;
    for (const auto& g : endpoints_.of(writer ? endpoints_.writers : endpoints_.readers, topic)) {
      if (endpoints_.participant_of.at(g) != node.participant) continue;
      if (!(writer ? node.writers : node.readers).count(g)) return false;
      any = true;
    }
    return any;
  }

  const std::string ns_ = unique("/cyclone");
  const std::string fqn_ = ns_ + "/controller";
  std::unique_ptr<ChildProcess> controller_;
  CycloneParticipant participant_{static_cast<dds_domainid_t>(snake_dc::runtime::domain_id_from_environment())};
  dds_entity_t discovery_info_ = [this] {
    dds_qos_t* q = reliable_qos(true);
    const dds_entity_t topic =
        dds_create_topic(participant_.get(), &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc,
                         "ros_discovery_info", nullptr, nullptr);
    const dds_entity_t r = dds_create_reader(participant_.get(), topic, q, nullptr);
    dds_delete_qos(q);
    return r;
  }();
  dds_entity_t publications_ =
      dds_create_reader(participant_.get(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  dds_entity_t subscriptions_ =
      dds_create_reader(participant_.get(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  DiscoveredEndpoints endpoints_;
};

TEST_F(CycloneddsClient, FindsTheNodeWithItsEndpointsSetsParametersAndDrivesTheLifecycle) {
  ASSERT_GE(discovery_info_, 0);
  // 1. The node and its endpoints, before configure: lifecycle and parameter services, events.
  const std::string rq = "rq" + fqn_, rr = "rr" + fqn_;
  auto node = wait_for_node([&](const NodeInfo& n) {
    return lists(n, "rt" + fqn_ + "/transition_event", true) && lists(n, rq + "/get_stateRequest", false) &&
           lists(n, rr + "/get_stateReply", true) && lists(n, rq + "/set_parametersRequest", false) &&
           lists(n, rr + "/list_parametersReply", true) && lists(n, "rt/parameter_events", true);
  });
  ASSERT_TRUE(node) << controller_->output();
  EXPECT_TRUE(endpoints_.of(endpoints_.writers, "rt" + ns_ + "/joint_commands").empty());  // made at configure

  // Hears /parameter_events from now on.
  dds_qos_t* q = reliable_qos();
  const dds_entity_t events_topic = dds_create_topic(participant_.get(), &rcl_interfaces_msg_dds__ParameterEvent__desc,
                                                     "rt/parameter_events", nullptr, nullptr);
  const dds_entity_t events = dds_create_reader(participant_.get(), events_topic, q, nullptr);
  dds_delete_qos(q);

  // 2. Parameters: list, set while unconfigured, get back.
  CycloneServiceClient<rcl_interfaces_srv_dds__ListParameters_Request_,
                       rcl_interfaces_srv_dds__ListParameters_Response_>
      list(participant_.get(), fqn_ + "/list_parameters", &rcl_interfaces_srv_dds__ListParameters_Request__desc,
           &rcl_interfaces_srv_dds__ListParameters_Response__desc, 0x1111);
  ASSERT_TRUE(list.wait_for_service(milliseconds(10000)));
  rcl_interfaces_srv_dds__ListParameters_Request_ list_request{};
  std::set<std::string> names;
  ASSERT_TRUE(list.call(list_request, [&](const auto& r) {
    for (std::uint32_t i = 0; i < r.result.names._length; ++i) names.insert(r.result.names._buffer[i]);
  }));
  EXPECT_TRUE(names.count("lateral.amplitude") && names.count("strategy") && names.count("use_sim_time"));
  EXPECT_GT(names.size(), 30u);

  CycloneServiceClient<rcl_interfaces_srv_dds__SetParameters_Request_, rcl_interfaces_srv_dds__SetParameters_Response_>
      set(participant_.get(), fqn_ + "/set_parameters", &rcl_interfaces_srv_dds__SetParameters_Request__desc,
          &rcl_interfaces_srv_dds__SetParameters_Response__desc, 0x2222);
  ASSERT_TRUE(set.wait_for_service(milliseconds(10000)));
  auto set_double = [&](const std::string& name, double value) {
    rcl_interfaces_msg_dds__Parameter_ p{};
    p.name = c_string(name);
    p.value.type = 3;  // PARAMETER_DOUBLE
    p.value.double_value = value;
    rcl_interfaces_srv_dds__SetParameters_Request_ request{};
    request.parameters._length = request.parameters._maximum = 1;
    request.parameters._buffer = &p;
    std::optional<std::pair<bool, std::string>> result;
    const bool answered = set.call(request, [&](const auto& r) {
      if (r.results._length == 1) result = {r.results._buffer[0].successful, r.results._buffer[0].reason};
    });
    dds_free(p.name);
    EXPECT_TRUE(answered) << name;
    return result.value_or(std::pair{false, std::string("no reply")});
  };
  EXPECT_EQ(set_double("lateral.mass", 2.5), (std::pair{true, std::string()}));
  EXPECT_EQ(
      set_double("module_count", 8.0).second,
      "Wrong parameter type, parameter {module_count} is of type {integer}, setting it to {double} is not allowed.");

  CycloneServiceClient<rcl_interfaces_srv_dds__GetParameters_Request_, rcl_interfaces_srv_dds__GetParameters_Response_>
      get(participant_.get(), fqn_ + "/get_parameters", &rcl_interfaces_srv_dds__GetParameters_Request__desc,
          &rcl_interfaces_srv_dds__GetParameters_Response__desc, 0x3333);
  ASSERT_TRUE(get.wait_for_service(milliseconds(10000)));
  auto get_double = [&](const std::string& name) {
    char* n = c_string(name);
    rcl_interfaces_srv_dds__GetParameters_Request_ request{};
    request.names._length = request.names._maximum = 1;
    request.names._buffer = &n;
    std::optional<double> value;
    EXPECT_TRUE(get.call(request, [&](const auto& r) {
      if (r.values._length == 1 && r.values._buffer[0].type == 3) value = r.values._buffer[0].double_value;
    }));
    dds_free(n);
    return value;
  };
  EXPECT_EQ(get_double("lateral.mass"), 2.5);

  // 3. Lifecycle with the request header: configure, activate, get_state.
  CycloneServiceClient<lifecycle_msgs_srv_dds__ChangeState_Request_, lifecycle_msgs_srv_dds__ChangeState_Response_>
      change(participant_.get(), fqn_ + "/change_state", &lifecycle_msgs_srv_dds__ChangeState_Request__desc,
             &lifecycle_msgs_srv_dds__ChangeState_Response__desc, 0x4444);
  CycloneServiceClient<lifecycle_msgs_srv_dds__GetState_Request_, lifecycle_msgs_srv_dds__GetState_Response_> state(
      participant_.get(), fqn_ + "/get_state", &lifecycle_msgs_srv_dds__GetState_Request__desc,
      &lifecycle_msgs_srv_dds__GetState_Response__desc, 0x5555);
  ASSERT_TRUE(change.wait_for_service(milliseconds(10000)) && state.wait_for_service(milliseconds(10000)));
  auto transition = [&](std::uint8_t id) {
    lifecycle_msgs_srv_dds__ChangeState_Request_ request{};
    request.transition.id = id;
    request.transition.label = c_string("");
    bool success = false;
    EXPECT_TRUE(change.call(
        request, [&](const auto& r) { success = r.success; }, milliseconds(15000)));
    dds_free(request.transition.label);
    return success;
  };
  auto current = [&] {
    lifecycle_msgs_srv_dds__GetState_Request_ request{};
    std::pair<int, std::string> s{-1, ""};
    EXPECT_TRUE(state.call(request, [&](const auto& r) { s = {r.current_state.id, r.current_state.label}; }));
    return s;
  };
  EXPECT_EQ(current(), (std::pair{1, std::string("unconfigured")}));
  ASSERT_TRUE(transition(1));  // configure
  EXPECT_EQ(current(), (std::pair{2, std::string("inactive")}));
  ASSERT_TRUE(transition(3));  // activate
  EXPECT_EQ(current(), (std::pair{3, std::string("active")}));

  // 4. ros_discovery_info follows: the endpoints configure made are listed, with the node's.
  node = wait_for_node([&](const NodeInfo& n) {
    return lists(n, "rt" + ns_ + "/joint_commands", true) && lists(n, "rt" + ns_ + "/joint_states", false);
  });
  ASSERT_TRUE(node);

  // 5. While active: the configured value held; a read-at-configure parameter is refused with the
  // reason, a live one is taken, and /parameter_events says so.
  EXPECT_EQ(get_double("lateral.mass"), 2.5);
  EXPECT_EQ(set_double("lateral.mass", 3.0),
            (std::pair{false, std::string("parameter 'lateral.mass' is read-only while the node is active: it is "
                                          "read at configure (set it while unconfigured)")}));
  EXPECT_EQ(set_double("lateral.amplitude", 0.6), (std::pair{true, std::string()}));
  EXPECT_EQ(get_double("lateral.amplitude"), 0.6);
  std::vector<std::pair<std::string, double>> changed;
  ASSERT_TRUE(wait_until(
      [&] {
        take_all<rcl_interfaces_msg_dds__ParameterEvent_>(
            events, [&](const rcl_interfaces_msg_dds__ParameterEvent_& e) {
              if (fqn_ != e.node) return;
              for (std::uint32_t i = 0; i < e.changed_parameters._length; ++i)
                changed.emplace_back(e.changed_parameters._buffer[i].name,
                                     e.changed_parameters._buffer[i].value.double_value);
            });
        return changed.size() >= 2;
      },
      milliseconds(5000)));
  EXPECT_EQ(changed, (std::vector<std::pair<std::string, double>>{{"lateral.mass", 2.5}, {"lateral.amplitude", 0.6}}));
}

// A cmd_vel from Cyclone DDS (geometry_msgs/Twist as rmw_cyclonedds writes it, best effort as
// teleop_twist_joy's default QoS allows) steers the simulated snake: ahead and left for 8 s of a
// realtime run turns the body counter-clockwise.
// /diagnostics as a Cyclone-based rqt_robot_monitor reads it: the controller's status, named
// after the node, with its lifecycle state and counters.
TEST_F(CycloneddsClient, ReadsTheControllersDiagnostics) {
  dds_qos_t* q = reliable_qos();
  const dds_entity_t topic = dds_create_topic(participant_.get(), &diagnostic_msgs_msg_dds__DiagnosticArray__desc,
                                              "rt/diagnostics", nullptr, nullptr);
  const dds_entity_t reader = dds_create_reader(participant_.get(), topic, q, nullptr);
  dds_delete_qos(q);
  ASSERT_GE(reader, 0);
  std::map<std::string, std::string> values;
  int level = -1;
  std::string message, hardware_id;
  ASSERT_TRUE(wait_until(
      [&] {
        take_all<diagnostic_msgs_msg_dds__DiagnosticArray_>(
            reader, [&](const diagnostic_msgs_msg_dds__DiagnosticArray_& a) {
              for (std::uint32_t i = 0; i < a.status._length; ++i) {
                const auto& s = a.status._buffer[i];
                if (fqn_ != s.name) continue;  // other tests' nodes may share the domain's /diagnostics
                level = s.level;
                message = s.message;
                hardware_id = s.hardware_id;
                for (std::uint32_t k = 0; k < s.values._length; ++k)
                  values[s.values._buffer[k].key] = s.values._buffer[k].value;
              }
            });
        return !values.empty();
      },
      milliseconds(15000)))
      << controller_->output();
  EXPECT_EQ(level, 0);
  EXPECT_EQ(message, "ok");
  EXPECT_EQ(hardware_id, fqn_);
  EXPECT_EQ(values["lifecycle_state"], "unconfigured");
  EXPECT_EQ(values["malformed_service_requests"], "0");
  EXPECT_EQ(values["rejected_cmd_vel"], "0");
  EXPECT_EQ(values.count("rejected_joint_states"), 1u);
}

TEST(CycloneddsCmdVel, ATwistFromCycloneSteersTheSimulatedSnakeClampedToItsLimits) {
  const std::string ns = unique("/cyclone_drive");
  const fs::path out = fresh_dir("cyclone_drive");
  ChildProcess launch({built("snake_launch"), source("config/launch/teleop_demo.yaml"), "--duration", "11",
                       "--no-plots", "--no-video", "--no-bag", "--output", out.string(), "--namespace", ns,
                       // Realtime on a loaded host (CI, the suite beside a demo): wall-clock timeouts
                       // with the lockstep margin (params/hal_lockstep.yaml), not a fault on a stall.
                       "-p", "hal:module_timeout:=2.0", "-p", "hal:command_lifetime:=2.0"});
  CycloneParticipant participant(static_cast<dds_domainid_t>(snake_dc::runtime::domain_id_from_environment()));
  const dds_entity_t topic = dds_create_topic(participant.get(), &geometry_msgs_msg_dds__Twist__desc,
                                              ("rt" + ns + "/cmd_vel").c_str(), nullptr, nullptr);
  const dds_entity_t writer = dds_create_writer(participant.get(), topic, nullptr, nullptr);
  ASSERT_GE(writer, 0);
  ASSERT_TRUE(wait_until([&] { return last_ground_truth_time(out) > 1.0; }, milliseconds(60000))) << launch.output();
  const double from = last_ground_truth_time(out);
  // teleop_twist_keyboard's defaults (speed 0.5 m/s, turn 1.0 rad/s): clamped to the controller's
  // teleop.max_linear 0.05 and max_angular 0.5, as diff_drive_controller would, and driven.
  geometry_msgs_msg_dds__Twist_ twist{};
  twist.linear.x = 0.5;
  twist.angular.z = 1.0;
  ASSERT_TRUE(wait_until(
      [&] {
        dds_write(writer, &twist);
        return last_ground_truth_time(out) > from + 8.0;
      },
      milliseconds(60000)));
  ASSERT_EQ(launch.wait(milliseconds(60000)), 0) << launch.output();
  const double turn = turned(headings(out), from + 1.0, from + 8.0);
  std::printf("turned %.3f rad counter-clockwise in 7 s\n", turn);
  EXPECT_GT(turn, 0.5);
  std::string controller_log;
  for (const auto& run : fs::directory_iterator(out))
    if (fs::exists(run.path() / "logs" / "controller.log"))
      controller_log = read_text((run.path() / "logs" / "controller.log").string());
  EXPECT_NE(controller_log.find("cmd_vel clamped to max_linear = 0.05 m/s, max_angular = 0.5 rad/s"), std::string::npos)
      << controller_log;
  fs::remove_all(out);
}

// The Traverse action from an independent stack, the rmw_cyclonedds way: a Cyclone client sends
// a goal to the controller of the running simulated snake, hears its feedback and status, gets
// the result (reached); then sends a second goal and cancels it (canceled).
TEST(CycloneddsTraverse, AGoalIsReachedWithFeedbackAndASecondIsCanceled) {
  const std::string ns = unique("/cyclone_traverse");
  const std::string action = ns + "/traverse/_action/";
  const fs::path out = fresh_dir("cyclone_traverse");
  ChildProcess launch({built("snake_launch"), source("config/launch/teleop_demo.yaml"), "--duration", "0", "--no-plots",
                       "--no-video", "--no-bag", "--output", out.string(), "--namespace", ns, "-p",
                       "hal:module_timeout:=2.0", "-p", "hal:command_lifetime:=2.0"});
  CycloneParticipant participant(static_cast<dds_domainid_t>(snake_dc::runtime::domain_id_from_environment()));
  using SendGoal = CycloneServiceClient<snake_msgs_action_dds__Traverse_SendGoal_Request_,
                                        snake_msgs_action_dds__Traverse_SendGoal_Response_>;
  using GetResult = CycloneServiceClient<snake_msgs_action_dds__Traverse_GetResult_Request_,
                                         snake_msgs_action_dds__Traverse_GetResult_Response_>;
  using CancelGoal =
      CycloneServiceClient<action_msgs_srv_dds__CancelGoal_Request_, action_msgs_srv_dds__CancelGoal_Response_>;
  SendGoal send_goal(participant.get(), action + "send_goal", &snake_msgs_action_dds__Traverse_SendGoal_Request__desc,
                     &snake_msgs_action_dds__Traverse_SendGoal_Response__desc, 0x5a5a0001);
  GetResult get_result(participant.get(), action + "get_result",
                       &snake_msgs_action_dds__Traverse_GetResult_Request__desc,
                       &snake_msgs_action_dds__Traverse_GetResult_Response__desc, 0x5a5a0002);
  CancelGoal cancel_goal(participant.get(), action + "cancel_goal", &action_msgs_srv_dds__CancelGoal_Request__desc,
                         &action_msgs_srv_dds__CancelGoal_Response__desc, 0x5a5a0003);
  dds_qos_t* volatile_qos = reliable_qos();
  dds_qos_t* status_qos = reliable_qos(true);  // rcl_action's status: transient local
  const dds_entity_t feedback_reader =
      dds_create_reader(participant.get(),
                        dds_create_topic(participant.get(), &snake_msgs_action_dds__Traverse_FeedbackMessage__desc,
                                         ("rt" + action + "feedback").c_str(), nullptr, nullptr),
                        volatile_qos, nullptr);
  const dds_entity_t status_reader =
      dds_create_reader(participant.get(),
                        dds_create_topic(participant.get(), &action_msgs_msg_dds__GoalStatusArray__desc,
                                         ("rt" + action + "status").c_str(), nullptr, nullptr),
                        status_qos, nullptr);
  dds_delete_qos(volatile_qos);
  dds_delete_qos(status_qos);
  ASSERT_GE(feedback_reader, 0);
  ASSERT_GE(status_reader, 0);
  ASSERT_TRUE(send_goal.wait_for_service(milliseconds(60000))) << launch.output();
  ASSERT_TRUE(get_result.wait_for_service(milliseconds(10000)));
  ASSERT_TRUE(cancel_goal.wait_for_service(milliseconds(10000)));

  auto goal_request = [](std::uint8_t tag, double x, double tolerance) {
    snake_msgs_action_dds__Traverse_SendGoal_Request_ r{};
    for (int i = 0; i < 16; ++i) r.goal_id.uuid[i] = static_cast<std::uint8_t>(tag + i);
    r.goal.target.x = x;
    r.goal.relative = true;
    r.goal.tolerance = tolerance;
    return r;
  };
  // Refused until the controller is active with its odometry: send until one is accepted.
  auto send = [&](std::uint8_t tag, double x, double tolerance) {
    bool accepted = false;
    wait_until(
        [&] {
          auto r = goal_request(tag, x, tolerance);
          send_goal.call(r, [&](const auto& response) { accepted = response.accepted; });
          if (!accepted) {
            ++tag;  // a refused id is not known to the server; a fresh one all the same
            std::this_thread::sleep_for(milliseconds(500));
          }
          return accepted;
        },
        milliseconds(60000));
    return accepted ? std::optional<std::uint8_t>(tag) : std::nullopt;
  };
  const auto a = send(1, 0.25, 0.1);
  ASSERT_TRUE(a) << launch.output();
  const auto a_id = goal_request(*a, 0, 0).goal_id;

  std::vector<double> remaining;
  std::set<int> statuses;
  auto hear = [&](const unique_identifier_msgs_msg_dds__UUID_& id) {
    take_all<snake_msgs_action_dds__Traverse_FeedbackMessage_>(
        feedback_reader, [&](const snake_msgs_action_dds__Traverse_FeedbackMessage_& f) {
          if (std::memcmp(f.goal_id.uuid, id.uuid, 16) == 0) remaining.push_back(f.feedback.distance_remaining);
        });
    take_all<action_msgs_msg_dds__GoalStatusArray_>(status_reader, [&](const action_msgs_msg_dds__GoalStatusArray_& s) {
      for (std::uint32_t i = 0; i < s.status_list._length; ++i)
        if (std::memcmp(s.status_list._buffer[i].goal_info.goal_id.uuid, id.uuid, 16) == 0)
          statuses.insert(s.status_list._buffer[i].status);
    });
  };
  snake_msgs_action_dds__Traverse_GetResult_Request_ ask{};
  ask.goal_id = a_id;
  int status = -1;
  std::uint8_t outcome = 0;
  double made_good = 0;
  std::thread listener([&] {
    get_result.call(
        ask,
        [&](const auto& r) {
          status = r.status;
          outcome = r.result.outcome;
          made_good = r.result.distance_made_good;
        },
        milliseconds(120000));
  });
  while (status < 0 && launch.running()) {
    hear(a_id);
    std::this_thread::sleep_for(milliseconds(20));
  }
  listener.join();
  hear(a_id);
  ASSERT_EQ(status, 4) << "SUCCEEDED; " << launch.output();
  EXPECT_EQ(outcome, 1) << "OUTCOME_REACHED";
  EXPECT_GT(made_good, 0.1);
  ASSERT_GE(remaining.size(), 3u) << "feedback every 0.1 s of sim time";
  EXPECT_LT(remaining.back(), remaining.front());
  EXPECT_TRUE(statuses.count(2)) << "EXECUTING was on the status topic";
  std::printf("goal A: %zu feedback messages, %.3f -> %.3f m, made good %.3f m\n", remaining.size(), remaining.front(),
              remaining.back(), made_good);

  // Goal B, far away: feedback comes, then the cancel is taken and the result is CANCELED.
  const auto b = send(100, 5.0, 0.1);
  ASSERT_TRUE(b);
  const auto b_id = goal_request(*b, 0, 0).goal_id;
  remaining.clear();
  ASSERT_TRUE(wait_until(
      [&] {
        hear(b_id);
        return !remaining.empty();
      },
      milliseconds(30000)));
  action_msgs_srv_dds__CancelGoal_Request_ cancel{};
  cancel.goal_info.goal_id = b_id;
  int code = -1;
  std::uint32_t canceling = 0;
  ASSERT_TRUE(cancel_goal.call(cancel, [&](const auto& r) {
    code = r.return_code;
    canceling = r.goals_canceling._length;
  }));
  EXPECT_EQ(code, 0) << "ERROR_NONE";
  EXPECT_EQ(canceling, 1u);
  ask.goal_id = b_id;
  status = -1;
  ASSERT_TRUE(get_result.call(
      ask,
      [&](const auto& r) {
        status = r.status;
        outcome = r.result.outcome;
      },
      milliseconds(30000)));
  EXPECT_EQ(status, 5) << "CANCELED";
  EXPECT_EQ(outcome, 3) << "OUTCOME_CANCELED";
  launch.signal(SIGTERM);
  EXPECT_EQ(launch.wait(milliseconds(30000)), 0) << launch.output();
  fs::remove_all(out);
}
