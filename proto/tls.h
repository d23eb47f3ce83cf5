// TLS for the wire, by flag: the coordinator serves with --tls-cert and
// --tls-key (and, for mutual TLS, --tls-client-ca: workers must present a
// certificate it signed); workers trust --tls-ca and present --tls-cert /
// --tls-key when asked. Without any of them the wire is plaintext (the
// token still guards every call).
#pragma once

#include <memory>
#include <string>

#include <grpcpp/security/credentials.h>
#include <grpcpp/security/server_credentials.h>

namespace bdlc {

struct TlsFiles {
  std::string ca;         // PEM certificates to trust (client: the server's; server: clients')
  std::string cert, key;  // PEM certificate chain and private key of this end
  bool enabled() const { return !ca.empty() || !cert.empty(); }
};

// Throws InputError naming the file that cannot be read, or the flag
// missing its partner (a cert without a key).
std::shared_ptr<grpc::ServerCredentials> MakeServerCredentials(const TlsFiles& tls);
std::shared_ptr<grpc::ChannelCredentials> MakeChannelCredentials(const TlsFiles& tls);

}  // namespace bdlc
