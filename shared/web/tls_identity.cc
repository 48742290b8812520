#include "shared/web/tls_identity.h"

#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <array>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "shared/web/access_policy.h"

namespace handpick::web {
namespace {

constexpr long kValiditySeconds = 10L * 365 * 24 * 3600;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;
using Key = std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)>;
using Certificate = std::unique_ptr<X509, decltype(&X509_free)>;

[[noreturn]] void Fail(const std::string& what) {
  throw std::runtime_error(what +
                           " (check the folder's permissions, or name a certificate and "
                           "key of your own in the configuration)");
}

std::string SubjectAltNames(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) {
    if (!list.empty()) list += ',';
    list += (IsIpLiteral(name) ? "IP:" : "DNS:") + name;
  }
  return list;
}

Certificate SelfSigned(EVP_PKEY* key, const std::vector<std::string>& names) {
  Certificate certificate(X509_new(), X509_free);
  std::array<unsigned char, 16> serial{};
  if (!certificate || RAND_bytes(serial.data(), serial.size()) != 1) return {nullptr, X509_free};
  serial[0] &= 0x7f;  // a positive serial number
  BIGNUM* serial_number = BN_bin2bn(serial.data(), serial.size(), nullptr);
  BN_to_ASN1_INTEGER(serial_number, X509_get_serialNumber(certificate.get()));
  BN_free(serial_number);
  X509_set_version(certificate.get(), 2);
  X509_gmtime_adj(X509_getm_notBefore(certificate.get()), -3600);  // a clock a little behind
  X509_gmtime_adj(X509_getm_notAfter(certificate.get()), kValiditySeconds);
  X509_set_pubkey(certificate.get(), key);
  X509_NAME* subject = X509_get_subject_name(certificate.get());
  const std::string common_name = "handpick " + (names.empty() ? "localhost" : names.front());
  X509_NAME_add_entry_by_txt(subject, "CN", MBSTRING_UTF8,
                             reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1,
                             0);
  X509_set_issuer_name(certificate.get(), subject);
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, certificate.get(), certificate.get(), nullptr, nullptr, 0);
  const std::string alt_names = SubjectAltNames(names);
  if (!alt_names.empty()) {
    X509_EXTENSION* extension =
        X509V3_EXT_conf_nid(nullptr, &context, NID_subject_alt_name, alt_names.c_str());
    if (extension == nullptr) return {nullptr, X509_free};
    X509_add_ext(certificate.get(), extension, -1);
    X509_EXTENSION_free(extension);
  }
  if (X509_sign(certificate.get(), key, EVP_sha256()) == 0) return {nullptr, X509_free};
  return certificate;
}

void WriteKey(const std::filesystem::path& file, EVP_PKEY* key) {
  const mode_t old_mask = umask(077);  // owner only from the first byte written
  File out(std::fopen(file.c_str(), "w"));
  umask(old_mask);
  if (!out || PEM_write_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1) {
    Fail("cannot write the TLS key " + file.string());
  }
}

void WriteCertificate(const std::filesystem::path& file, X509* certificate) {
  File out(std::fopen(file.c_str(), "w"));
  if (!out || PEM_write_X509(out.get(), certificate) != 1) {
    Fail("cannot write the TLS certificate " + file.string());
  }
}

}  // namespace

TlsFiles EnsureSelfSignedCertificate(const std::filesystem::path& folder,
                                     const std::vector<std::string>& names) {
  const TlsFiles files{.certificate_file = (folder / "tls-certificate.pem").string(),
                       .private_key_file = (folder / "tls-key.pem").string()};
  std::error_code error;
  if (std::filesystem::exists(files.certificate_file, error) &&
      std::filesystem::exists(files.private_key_file, error)) {
    return files;
  }
  std::filesystem::create_directories(folder, error);
  if (error) Fail("cannot make the folder " + folder.string() + ": " + error.message());
  Key key(EVP_EC_gen("P-256"), EVP_PKEY_free);
  if (!key) Fail("cannot make a TLS key");
  const Certificate certificate = SelfSigned(key.get(), names);
  if (!certificate) Fail("cannot make a self-signed TLS certificate");
  WriteKey(files.private_key_file, key.get());
  WriteCertificate(files.certificate_file, certificate.get());
  return files;
}

std::string CertificateFingerprint(const std::string& certificate_file) {
  File in(std::fopen(certificate_file.c_str(), "r"));
  if (!in) throw std::runtime_error("cannot read the TLS certificate " + certificate_file);
  const Certificate certificate(PEM_read_X509(in.get(), nullptr, nullptr, nullptr), X509_free);
  if (!certificate) {
    throw std::runtime_error(certificate_file + " is not a PEM certificate");
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  X509_digest(certificate.get(), EVP_sha256(), digest.data(), &length);
  std::string text = "SHA-256 ";
  for (unsigned int i = 0; i < length; ++i) {
    char byte[4];
    std::snprintf(byte, sizeof byte, i + 1 < length ? "%02X:" : "%02X", digest[i]);
    text += byte;
  }
  return text;
}

}  // namespace handpick::web
