#include "proto/tls.h"

#include <fstream>
#include <sstream>

#include <grpcpp/security/credentials.h>
#include <grpcpp/security/server_credentials.h>

#include "renderer/core/error.h"

namespace bdlc {
namespace {

std::string ReadPem(const std::string& path, const char* flag) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, "cannot read the {} file", flag);
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().find("-----BEGIN ") == std::string::npos) ThrowInputError(path, "{}: not a PEM file", flag);
  return ss.str();
}

void CheckPair(const TlsFiles& tls) {
  if (tls.cert.empty() != tls.key.empty())
    throw UsageError(tls.cert.empty() ? "--tls-key" : "--tls-cert", "--tls-cert and --tls-key go together");
}

}  // namespace

std::shared_ptr<grpc::ServerCredentials> MakeServerCredentials(const TlsFiles& tls) {
  if (!tls.enabled()) return grpc::InsecureServerCredentials();
  CheckPair(tls);
  if (tls.cert.empty()) throw UsageError("--tls-client-ca", "needs --tls-cert and --tls-key");
  grpc::SslServerCredentialsOptions o(tls.ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                                     : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
  if (!tls.ca.empty()) o.pem_root_certs = ReadPem(tls.ca, "--tls-client-ca");
  o.pem_key_cert_pairs.push_back({ReadPem(tls.key, "--tls-key"), ReadPem(tls.cert, "--tls-cert")});
  return grpc::SslServerCredentials(o);
}

std::shared_ptr<grpc::ChannelCredentials> MakeChannelCredentials(const TlsFiles& tls) {
  if (!tls.enabled()) return grpc::InsecureChannelCredentials();
  CheckPair(tls);
  grpc::SslCredentialsOptions o;
  if (!tls.ca.empty()) o.pem_root_certs = ReadPem(tls.ca, "--tls-ca");
  if (!tls.cert.empty()) {
    o.pem_private_key = ReadPem(tls.key, "--tls-key");
    o.pem_cert_chain = ReadPem(tls.cert, "--tls-cert");
  }
  return grpc::SslCredentials(o);
}

}  // namespace bdlc
