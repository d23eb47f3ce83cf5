// TLS on the wire with certificates made for the test (openssl): a worker
// that trusts the coordinator's CA renders the frame bit for bit; a
// plaintext worker cannot join; with mutual TLS a worker needs a
// certificate the coordinator's client CA signed.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

constexpr const char* kFrame = "--method pt --spp 4 --res 32x32 --set tile_size=16 --seed 6";

class Tls : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists("/usr/bin/openssl")) GTEST_SKIP() << "openssl is missing: cannot make test certificates";
    dir_ = test::TempDir("tls");
    std::string d = dir_.string();
    // A CA, and a server and a client certificate it signs (EC P-256: quick).
    std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
    std::string script =
        "cd " + d + " && openssl req -x509" + key + " -keyout ca.key -out ca.pem -days 1 -subj /CN=bdlc-test-ca" +
        " && openssl req" + key + " -keyout server.key -out server.csr -subj /CN=localhost" +
        " && printf 'subjectAltName=IP:127.0.0.1,DNS:localhost\\n' > san.ext" +
        " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 1 -extfile san.ext -out server.pem" +
        " && openssl req" + key + " -keyout client.key -out client.csr -subj /CN=worker" +
        " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 1 -out client.pem" +
        " && printf 'tok\\n' > token && chmod 600 token *.key";
    test::CommandResult r = test::Run(script);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    test::CommandResult ref = test::Bdlc(std::string("render ") + kFrame + " --log-level error -o " + d + "/ref.exr");
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
  }
  void TearDown() override {
    if (coordinator_ > 0) {
      kill(coordinator_, SIGKILL);
      test::WaitExit(coordinator_);
    }
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string F(const std::string& name) { return (dir_ / name).string(); }

  std::string Start(const std::string& tls) {
    coordinator_ = test::Spawn(std::string(BDLC_BINARY) + " coordinator " + kFrame + " --listen 127.0.0.1:0 " + tls +
                               " --log-level error --token-file " + F("token") + " --address-file " + F("address") +
                               " -o " + F("out.exr"));
    return test::WaitForLine(F("address"));
  }
  test::CommandResult Worker(const std::string& address, const std::string& tls) {
    return test::Run(test::WorkerBinary() + " --coordinator " + address + " --token-file " + F("token") +
                     " --threads 1 --give-up 2 " + tls);
  }
  void ExpectDoneWithTheInProcessImage() {
    EXPECT_EQ(test::WaitExit(coordinator_), 0);
    coordinator_ = -1;
    EXPECT_EQ(ReadExr(F("out.exr")).pixels, ReadExr(F("ref.exr")).pixels);
  }

  fs::path dir_;
  pid_t coordinator_ = -1;
};

TEST_F(Tls, AWorkerTrustingTheCaRendersTheFrameAndAPlaintextOneCannotJoin) {
  std::string address = Start("--tls-cert " + F("server.pem") + " --tls-key " + F("server.key"));
  ASSERT_FALSE(address.empty());
  test::CommandResult plain = Worker(address, "");
  EXPECT_EQ(plain.exit_code, 1) << plain.output;
  test::CommandResult w = Worker(address, "--tls-ca " + F("ca.pem"));
  EXPECT_EQ(w.exit_code, 0) << w.output;
  ExpectDoneWithTheInProcessImage();
}

TEST_F(Tls, MutualTlsNeedsAWorkerCertificate) {
  std::string address = Start("--tls-cert " + F("server.pem") + " --tls-key " + F("server.key") +
                              " --tls-client-ca " + F("ca.pem"));
  ASSERT_FALSE(address.empty());
  test::CommandResult anonymous = Worker(address, "--tls-ca " + F("ca.pem"));
  EXPECT_EQ(anonymous.exit_code, 1) << anonymous.output;
  test::CommandResult w = Worker(address, "--tls-ca " + F("ca.pem") + " --tls-cert " + F("client.pem") +
                                              " --tls-key " + F("client.key"));
  EXPECT_EQ(w.exit_code, 0) << w.output;
  ExpectDoneWithTheInProcessImage();
}

TEST_F(Tls, ACertificateWithoutItsKeyIsAUsageError) {
  test::CommandResult r = test::Bdlc(std::string("coordinator ") + kFrame + " --tls-cert " + F("server.pem"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--tls-cert and --tls-key go together"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bdlc
