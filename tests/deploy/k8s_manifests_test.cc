// deploy/k8s checked offline (no cluster here): the manifests parse, and
// what must agree across them does — the workers reach the coordinator's
// Service on the port it listens on, both read the token from the Secret
// mounted owner-only, tiles come from leases (an Indexed Job that passes no
// index), the journal and the frame live on the coordinator's volume, and
// the image is this build's version. `kubectl kustomize` renders the set
// when kubectl is installed.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "proto/wire_version.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

const fs::path kDir = fs::path(BDLC_SOURCE_DIR) / "deploy" / "k8s";

// Every document of every manifest, by "Kind/name".
std::map<std::string, YAML::Node> Objects() {
  std::map<std::string, YAML::Node> out;
  for (const char* file : {"token-secret.yaml", "coordinator.yaml", "workers.yaml"})
    for (const YAML::Node& doc : YAML::LoadAllFromFile((kDir / file).string()))
      out[doc["kind"].as<std::string>() + "/" + doc["metadata"]["name"].as<std::string>()] = doc;
  return out;
}

// The value after `flag` in a container's args (or, for the coordinator's
// shell line, in its text).
std::string Flag(const YAML::Node& container, const std::string& flag) {
  std::string line;
  for (const YAML::Node& a : container["args"]) line += a.as<std::string>() + " ";
  size_t at = line.find(flag + " ");
  if (at == std::string::npos) return {};
  at += flag.size() + 1;
  return line.substr(at, line.find(' ', at) - at);
}

// The volume mounted at the longest mountPath that prefixes `path`.
YAML::Node VolumeFor(const YAML::Node& pod, const std::string& path) {
  std::string name, best;
  for (const YAML::Node& m : pod["containers"][0]["volumeMounts"]) {
    std::string mp = m["mountPath"].as<std::string>();
    if (path.rfind(mp + "/", 0) == 0 && mp.size() > best.size()) best = mp, name = m["name"].as<std::string>();
  }
  for (const YAML::Node& v : pod["volumes"])
    if (v["name"].as<std::string>() == name) return v;
  return YAML::Node();
}

TEST(K8sManifests, WorkersCoordinatorAndSecretAgree) {
  std::map<std::string, YAML::Node> o = Objects();
  ASSERT_TRUE(o.count("Job/bdlc-coordinator") && o.count("Service/bdlc-coordinator") &&
              o.count("Job/bdlc-workers") && o.count("Secret/bdlc-token"));
  YAML::Node cpod = o["Job/bdlc-coordinator"]["spec"]["template"]["spec"];
  YAML::Node wjob = o["Job/bdlc-workers"]["spec"];
  YAML::Node wpod = wjob["template"]["spec"];
  YAML::Node coordinator = cpod["containers"][0], worker = wpod["containers"][0];
  YAML::Node service = o["Service/bdlc-coordinator"]["spec"];

  // The address workers dial is the Service, on the port the coordinator listens on.
  std::string listen = Flag(coordinator, "--listen");
  std::string port = listen.substr(listen.rfind(':') + 1);
  EXPECT_EQ(listen.substr(0, listen.rfind(':')), "0.0.0.0") << "reachable from other pods";
  EXPECT_EQ(coordinator["ports"][0]["containerPort"].as<std::string>(), port);
  EXPECT_EQ(service["ports"][0]["port"].as<std::string>(), port);
  EXPECT_EQ(service["ports"][0]["targetPort"].as<std::string>(), coordinator["ports"][0]["name"].as<std::string>());
  EXPECT_EQ(Flag(worker, "--coordinator"), o["Service/bdlc-coordinator"]["metadata"]["name"].as<std::string>() + ":" + port);
  for (const auto& kv : service["selector"])
    EXPECT_EQ(o["Job/bdlc-coordinator"]["spec"]["template"]["metadata"]["labels"][kv.first.as<std::string>()].as<std::string>(),
              kv.second.as<std::string>())
        << "the Service selects the coordinator's pod";

  // Both read the token from the Secret, owner-only (bdlc refuses anything wider).
  for (const auto& pc : {std::pair{cpod, coordinator}, std::pair{wpod, worker}}) {
    const YAML::Node &pod = pc.first, &container = pc.second;
    std::string token = Flag(container, "--token-file");
    YAML::Node v = VolumeFor(pod, token);
    ASSERT_TRUE(v && v["secret"]) << token << " is not on a Secret volume";
    EXPECT_EQ(v["secret"]["secretName"].as<std::string>(), "bdlc-token");
    EXPECT_EQ(v["secret"]["defaultMode"].as<std::string>(), "0400");
    EXPECT_EQ(fs::path(token).filename(), "token");
    EXPECT_TRUE(o["Secret/bdlc-token"]["stringData"]["token"]) << "the Secret's key is the file's name";
  }

  // Leases, not an index → tile map: identical pods, no index passed.
  EXPECT_EQ(wjob["completionMode"].as<std::string>(), "Indexed");
  EXPECT_EQ(wjob["completions"].as<int>(), wjob["parallelism"].as<int>());
  for (const YAML::Node& a : worker["args"])
    EXPECT_EQ(a.as<std::string>().find("JOB_COMPLETION_INDEX"), std::string::npos);

  // The journal and the frame outlive a coordinator pod.
  for (const char* flag : {"--journal", "-o"}) {
    YAML::Node v = VolumeFor(cpod, Flag(coordinator, flag));
    ASSERT_TRUE(v) << flag;
    EXPECT_TRUE(v["persistentVolumeClaim"]) << flag << " must be on the persistent volume";
  }

  // One image, of this build: workers of another version are refused at Join.
  std::string image = "bdlc:" + std::string(kBuildVersion);
  EXPECT_EQ(coordinator["image"].as<std::string>(), image);
  EXPECT_EQ(worker["image"].as<std::string>(), image);
}

TEST(K8sManifests, KustomizeRendersTheSet) {
  if (!fs::exists("/usr/bin/kubectl")) GTEST_SKIP() << "kubectl is not installed: only the YAML checks ran";
  test::CommandResult r = test::Run("kubectl kustomize " + kDir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("kind: Job"), std::string::npos);
}

}  // namespace
}  // namespace bdlc
