#include "shared/dds/security_diagnosis.h"

#include <fmt/format.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <memory>

namespace handpick::dds {
namespace {

struct OpenSslFree {
  void operator()(BIO* p) const { BIO_free_all(p); }
  void operator()(X509* p) const { X509_free(p); }
  void operator()(X509_STORE* p) const { X509_STORE_free(p); }
  void operator()(X509_STORE_CTX* p) const { X509_STORE_CTX_free(p); }
  void operator()(PKCS7* p) const { PKCS7_free(p); }
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
};
template <class T>
using Owned = std::unique_ptr<T, OpenSslFree>;

// OpenSSL's most recent error as text (and clears the queue), or `fallback`.
std::string LastOpenSslError(const char* fallback) {
  const unsigned long code = ERR_get_error();
  ERR_clear_error();
  if (code == 0) return fallback;
  char text[256];
  ERR_error_string_n(code, text, sizeof(text));
  return text;
}

Owned<X509> ReadCertificate(const std::filesystem::path& path) {
  Owned<BIO> file(BIO_new_file(path.c_str(), "r"));
  if (!file) return nullptr;
  return Owned<X509>(PEM_read_bio_X509(file.get(), nullptr, nullptr, nullptr));
}

// A trust store holding only `ca`, or nullptr.
Owned<X509_STORE> StoreOf(const std::filesystem::path& ca) {
  Owned<X509> ca_cert = ReadCertificate(ca);
  Owned<X509_STORE> store(X509_STORE_new());
  if (!ca_cert || !store || X509_STORE_add_cert(store.get(), ca_cert.get()) != 1) return nullptr;
  return store;
}

std::string SubjectOf(const std::filesystem::path& certificate) {
  const Owned<X509> cert = ReadCertificate(certificate);
  if (!cert) return "?";
  Owned<BIO> out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert.get()), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

std::string CheckPrivateKeyMatches(const std::filesystem::path& key,
                                   const std::filesystem::path& certificate) {
  Owned<BIO> file(BIO_new_file(key.c_str(), "r"));
  Owned<EVP_PKEY> pkey(file ? PEM_read_bio_PrivateKey(file.get(), nullptr, nullptr, nullptr)
                            : nullptr);
  const Owned<X509> cert = ReadCertificate(certificate);
  if (!pkey) return LastOpenSslError("not a PEM private key");
  if (!cert || X509_check_private_key(cert.get(), pkey.get()) != 1) {
    ERR_clear_error();
    return "the key does not belong to the certificate";
  }
  return {};
}

}  // namespace

std::string CheckCertificateIssuedBy(const std::filesystem::path& certificate,
                                     const std::filesystem::path& ca) {
  const Owned<X509> cert = ReadCertificate(certificate);
  if (!cert) return LastOpenSslError("not a PEM certificate");
  const Owned<X509_STORE> store = StoreOf(ca);
  if (!store) return fmt::format("cannot read the CA certificate {}", ca.string());
  const Owned<X509_STORE_CTX> context(X509_STORE_CTX_new());
  if (!context || X509_STORE_CTX_init(context.get(), store.get(), cert.get(), nullptr) != 1) {
    return LastOpenSslError("cannot set up certificate verification");
  }
  if (X509_verify_cert(context.get()) == 1) return {};
  return X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get()));
}

std::string CheckSignedBy(const std::filesystem::path& signed_document,
                          const std::filesystem::path& ca) {
  Owned<BIO> file(BIO_new_file(signed_document.c_str(), "r"));
  if (!file) return "cannot open the file";
  BIO* content_raw = nullptr;
  const Owned<PKCS7> p7(SMIME_read_PKCS7(file.get(), &content_raw));
  const Owned<BIO> content(content_raw);
  if (!p7) return LastOpenSslError("not an S/MIME signed document");
  const Owned<X509_STORE> store = StoreOf(ca);
  if (!store) return fmt::format("cannot read the CA certificate {}", ca.string());
  Owned<BIO> sink(BIO_new(BIO_s_null()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content.get(), sink.get(), PKCS7_TEXT) == 1) {
    return {};
  }
  return LastOpenSslError("the signature does not verify");
}

std::string DiagnoseSecureParticipantFailure(const SecurityFiles& files, std::uint32_t domain_id) {
  const std::string remedy =
      "reinstall this identity's files as deploy/security/make-identities.sh made them";
  if (auto why = CheckCertificateIssuedBy(files.certificate, files.identity_ca); !why.empty()) {
    return fmt::format("identity certificate {} is not accepted by identity CA {} ({}); {}",
                       files.certificate.string(), files.identity_ca.string(), why, remedy);
  }
  if (auto why = CheckPrivateKeyMatches(files.private_key, files.certificate); !why.empty()) {
    return fmt::format("private key {} does not fit certificate {} ({}); {}",
                       files.private_key.string(), files.certificate.string(), why, remedy);
  }
  const std::pair<const char*, const std::filesystem::path*> documents[] = {
      {"governance", &files.governance}, {"permissions", &files.permissions}};
  for (const auto& [what, path] : documents) {
    if (auto why = CheckSignedBy(*path, files.permissions_ca); !why.empty()) {
      return fmt::format(
          "signed {} {} does not verify against permissions CA {} ({}): it was edited after "
          "signing or signed by another CA; {}",
          what, path->string(), files.permissions_ca.string(), why, remedy);
    }
  }
  return fmt::format(
      "the files verify, so the permissions {} do not grant subject '{}' of certificate {} on "
      "domain {}, or their validity has passed; use the permissions made for identity '{}' or "
      "re-sign them with deploy/security/make-identities.sh",
      files.permissions.string(), SubjectOf(files.certificate), files.certificate.string(),
      domain_id, files.identity);
}

}  // namespace handpick::dds
