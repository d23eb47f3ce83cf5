// The wire contract compiles, serialises and describes its service.
#include <gtest/gtest.h>

#include "proto/bdlc.grpc.pb.h"
#include "proto/bdlc.pb.h"

namespace {

TEST(Wire, JoinRequestRoundTrips) {
  bdlc::wire::JoinRequest req;
  req.mutable_build()->set_version("0.1.0");
  req.mutable_build()->set_protocol(1);
  req.set_worker_name("node-7");
  req.set_threads(2);
  std::string bytes = req.SerializeAsString();
  bdlc::wire::JoinRequest back;
  ASSERT_TRUE(back.ParseFromString(bytes));
  EXPECT_EQ(back.worker_name(), "node-7");
  EXPECT_EQ(back.build().protocol(), 1u);
  EXPECT_FALSE(back.ParseFromString("\xff\xff garbage"));
}

TEST(Wire, CoordinatorServiceHasTheFrameProtocol) {
  const auto* service = bdlc::wire::JoinRequest::descriptor()->file()->FindServiceByName("Coordinator");
  ASSERT_NE(service, nullptr);
  for (const char* m : {"Join", "FetchFrame", "Lease", "Submit"})
    ASSERT_NE(service->FindMethodByName(m), nullptr) << m;
  EXPECT_EQ(service->FindMethodByName("Join")->input_type()->full_name(), "bdlc.wire.JoinRequest");
  EXPECT_TRUE(service->FindMethodByName("FetchFrame")->server_streaming());
}

}  // namespace
