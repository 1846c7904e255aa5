// Service samples in both rmw wire formats: bytes as rmw_cyclonedds lays them out, round trips.
#include <gtest/gtest.h>

#include "lifecycle_msgs/srv/ChangeState.h"
#include "snake_dc/runtime/service_wire.hpp"

using namespace snake_dc::runtime;

TEST(ServiceWire, PlainSampleIsEncapsulationThenTheFields) {
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition().id(3);
  request.transition().label("activate");
  const auto bytes = encode_cdr(request, std::nullopt);
  // CDR_LE encapsulation, uint8 id, pad to 4, uint32 length 9, "activate\0".
  const std::vector<std::uint8_t> expected = {0, 1,   0,   0,   3,   0,   0,   0,   9,   0, 0,
                                              0, 'a', 'c', 't', 'i', 'v', 'a', 't', 'e', 0};
  EXPECT_EQ(bytes, expected);
  lifecycle_msgs::srv::ChangeState_Request back;
  ASSERT_TRUE(decode_cdr(bytes, back, nullptr));
  EXPECT_EQ(back, request);
}

TEST(ServiceWire, CycloneSampleStartsWithClientIdAndSequence) {
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition().id(1);
  const CycloneRequestHeader header{0x0102030405060708ull, 42};
  const auto bytes = encode_cdr(request, header);
  ASSERT_GE(bytes.size(), 4u + 16u + 1u);
  const std::vector<std::uint8_t> head(bytes.begin(), bytes.begin() + 21);
  const std::vector<std::uint8_t> expected = {0, 1, 0, 0, 8, 7, 6, 5, 4, 3, 2, 1, 42, 0, 0, 0, 0, 0, 0, 0, 1};
  EXPECT_EQ(head, expected);
  lifecycle_msgs::srv::ChangeState_Request back;
  CycloneRequestHeader got;
  ASSERT_TRUE(decode_cdr(bytes, back, &got));
  EXPECT_EQ(got, header);
  EXPECT_EQ(back, request);
}

TEST(ServiceWire, TruncatedBytesAreRefusedNotRead) {
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition().label("configure");
  const auto bytes = encode_cdr(request, CycloneRequestHeader{1, 2});
  lifecycle_msgs::srv::ChangeState_Request back;
  CycloneRequestHeader got;
  for (std::size_t n : {std::size_t{0}, std::size_t{3}, std::size_t{12}, bytes.size() - 3})
    EXPECT_FALSE(decode_cdr(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)),
                            back, &got))
        << n;
}
