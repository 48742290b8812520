// The server's TLS identity: a certificate and private key from PEM files the operator names,
// or a self-signed pair the program makes once in its state folder. A browser cannot check a
// self-signed certificate, so the program prints its SHA-256 fingerprint for the user to compare
// with what the browser shows before accepting it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace handpick::web {

struct TlsFiles {
  std::string certificate_file;  // PEM, the chain from the server's certificate up
  std::string private_key_file;  // PEM
};

// `folder`/tls-certificate.pem and tls-key.pem, made when either is missing: EC P-256, valid
// for ten years, named (CN and subjectAltName) by `names`, e.g. {"localhost", "127.0.0.1",
// "orchard-laptop"}; IP literals become IP entries. The key file is readable by its owner only.
// Throws std::runtime_error naming the file and what to do when it cannot be made.
TlsFiles EnsureSelfSignedCertificate(const std::filesystem::path& folder,
                                     const std::vector<std::string>& names);

// "SHA-256 AB:CD:..." of the first certificate in `certificate_file`; throws
// std::runtime_error when the file is unreadable or not a PEM certificate.
std::string CertificateFingerprint(const std::string& certificate_file);

}  // namespace handpick::web
