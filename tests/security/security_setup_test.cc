// DDS Security set-up without robots: the identity script's output and idempotence, revoking,
// the flags' checks before DDS starts, the Cyclone configuration they produce, the diagnosis of
// refused identities, and what each identity's permissions let it create.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "shared/dds/reader.h"
#include "shared/dds/security_diagnosis.h"
#include "shared/dds/security_identity_registry.h"
#include "shared/dds/security_participant.h"
#include "shared/dds/security_refusal_log.h"
#include "shared/dds/writer.h"
#include "tests/support/dds_test_env.h"
#include "tests/security/security_test_env.h"

namespace handpick::security_testing {
namespace {

using handpick::testing::TestDomain;
using ::testing::HasSubstr;

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The DdsError message of `make()`, or "" when it does not throw.
template <class Make>
std::string ErrorOf(Make make) {
  try {
    make();
  } catch (const dds::DdsError& e) {
    return e.what();
  }
  return {};
}

class SecuritySetupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string missing = MissingTool("openssl"); !missing.empty())
      GTEST_SKIP() << missing;
  }
  const SecurityMaterial& material() { return Material(); }
};

TEST_F(SecuritySetupTest, TheScriptMakesEveryFileWithPrivateKeysUnreadableToOthers) {
  for (const char* identity : {"operator", "robot", "monitor"}) {
    const dds::SecurityFiles files = dds::SecurityFilesFor(material().ours, identity);
    EXPECT_TRUE(dds::MissingSecurityFiles(files).empty()) << identity;
    const auto key_mode = std::filesystem::status(files.private_key).permissions();
    EXPECT_EQ(key_mode & (std::filesystem::perms::group_all | std::filesystem::perms::others_all),
              std::filesystem::perms::none)
        << files.private_key;
    EXPECT_EQ(dds::CheckCertificateIssuedBy(files.certificate, files.identity_ca), "");
    EXPECT_EQ(dds::CheckSignedBy(files.permissions, files.permissions_ca), "");
  }
  const std::string governance = ReadText(material().ours / "governance.xml");
  EXPECT_THAT(governance, HasSubstr("<allow_unauthenticated_participants>false<"));
  EXPECT_THAT(governance, HasSubstr("<rtps_protection_kind>ENCRYPT<"));
  EXPECT_THAT(governance, HasSubstr("<data_protection_kind>ENCRYPT<"));
  EXPECT_THAT(ReadText(material().ours / "governance.p7s"), HasSubstr("Content-Type: text/plain"));
}

TEST_F(SecuritySetupTest, ASecondRunKeepsEveryExistingFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("handpick-sec-idem-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunMakeIdentities({"--out", dir.string()}), 0);
  const std::string cert = ReadText(dir / "robot/cert.pem");
  const std::string permissions = ReadText(dir / "robot/permissions.p7s");
  ASSERT_EQ(RunMakeIdentities({"--out", dir.string()}), 0);
  EXPECT_EQ(ReadText(dir / "robot/cert.pem"), cert);
  EXPECT_EQ(ReadText(dir / "robot/permissions.p7s"), permissions);
  EXPECT_EQ(RunMakeIdentities({"--help"}), 0);
  EXPECT_EQ(RunMakeIdentities({"--bogus"}), 2);
  std::filesystem::remove_all(dir);
}

TEST_F(SecuritySetupTest, RevokingAnIdentityInvalidatesOnlyItsPermissions) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("handpick-sec-revoke-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunMakeIdentities({"--out", dir.string()}), 0);
  const std::string old_ca = ReadText(dir / "permissions_ca.pem");
  ASSERT_EQ(RunMakeIdentities({"--out", dir.string(), "--revoke", "monitor"}), 0);
  EXPECT_NE(ReadText(dir / "permissions_ca.pem"), old_ca) << "the permissions CA was not renewed";
  EXPECT_FALSE(std::filesystem::exists(dir / "monitor"));
  // The revoked identity's old permissions no longer verify; the others' new ones do.
  EXPECT_NE(dds::CheckSignedBy(dir / "revoked/monitor/permissions.p7s", dir / "permissions_ca.pem"),
            "");
  EXPECT_EQ(dds::CheckSignedBy(dir / "operator/permissions.p7s", dir / "permissions_ca.pem"), "");
  EXPECT_EQ(dds::CheckSignedBy(dir / "governance.p7s", dir / "permissions_ca.pem"), "");
  ASSERT_EQ(RunMakeIdentities({"--out", dir.string()}), 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "monitor"))
      << "a later run re-created the revoked identity";
  std::filesystem::remove_all(dir);
}

TEST_F(SecuritySetupTest, MissingFilesAreNamedBeforeDdsStarts) {
  const auto empty = std::filesystem::temp_directory_path() / "handpick-sec-empty";
  std::filesystem::create_directories(empty);
  const std::string error =
      ErrorOf([&] { dds::CheckSecurityFlags(SecureFlags(TestDomain(0), empty, "robot")); });
  EXPECT_THAT(error, HasSubstr("identity certificate " + (empty / "robot/cert.pem").string()));
  EXPECT_THAT(error, HasSubstr("make-identities.sh --out " + empty.string()));
  EXPECT_THAT(
      ErrorOf([&] { dds::CheckSecurityFlags(SecureFlags(TestDomain(0), material().ours, "")); }),
      HasSubstr("--dds-security needs --dds-identity"));
  EXPECT_THAT(ErrorOf([&] { dds::CheckSecurityFlags(SecureFlags(231, material().ours, "robot")); }),
              HasSubstr("--domain 231 is above 230"));
  EXPECT_EQ(ErrorOf([&] {
              dds::CheckSecurityFlags(SecureFlags(TestDomain(0), material().ours, "robot"));
            }),
            "");
}

TEST_F(SecuritySetupTest, TheFlagsAddTheSecuritySectionUnlessTheProfileHasOne) {
  dds::DdsFlags flags = SecureFlags(TestDomain(0), material().ours, "operator");
  std::string config = dds::ToParticipantOptions(flags).config;
  EXPECT_THAT(config, HasSubstr(R"(<Library path="dds_security_auth")"));
  EXPECT_THAT(config, HasSubstr("file:" + (material().ours / "operator/cert.pem").string()));
  flags.profile = std::string(std::getenv("HANDPICK_SOURCE_DIR")) + "/deploy/dds/secure.xml";
  config = dds::ToParticipantOptions(flags).config;
  EXPECT_EQ(config.find("<Security>"), std::string::npos) << config;
  EXPECT_TRUE(dds::SecurityRequested(flags));
  flags.security_dir.clear();
  EXPECT_THAT(ErrorOf([&] { dds::MakeParticipant(flags); }),
              HasSubstr("no security directory is given"));
  EXPECT_FALSE(dds::SecurityRequested(handpick::testing::LoopbackFlags(TestDomain(0))));
  dds::DdsFlags identity_only = handpick::testing::LoopbackFlags(TestDomain(0));
  identity_only.identity = "robot";
  EXPECT_THAT(ErrorOf([&] { dds::MakeParticipant(identity_only); }),
              HasSubstr("--dds-identity robot (or HANDPICK_IDENTITY) needs --dds-security DIR"));
}

TEST_F(SecuritySetupTest, TheSecureProfileWorksThroughItsEnvironmentVariables) {
  dds::DdsFlags flags = SecureFlags(TestDomain(1), material().ours, "monitor");
  flags.profile = std::string(std::getenv("HANDPICK_SOURCE_DIR")) + "/deploy/dds/secure.xml";
  {
    const dds::Participant participant = dds::MakeParticipant(flags);
    EXPECT_EQ(dds::IdentityOf(participant.handle()), "monitor");
  }
  unsetenv("HANDPICK_SECURITY_DIR");  // set for Cyclone's expansion of the profile
  unsetenv("HANDPICK_IDENTITY");
}

TEST_F(SecuritySetupTest, ARefusedIdentityIsExplainedByFileAndCause) {
  const std::string tampered = ErrorOf(
      [&] { dds::MakeParticipant(SecureFlags(TestDomain(2), material().tampered, "operator")); });
  EXPECT_THAT(tampered, HasSubstr("identity 'operator'"));
  EXPECT_THAT(tampered,
              HasSubstr("signed governance " + (material().tampered / "governance.p7s").string()));
  EXPECT_THAT(tampered, HasSubstr("edited after signing"));
  const std::string impostor = ErrorOf(
      [&] { dds::MakeParticipant(SecureFlags(TestDomain(3), material().impostor, "operator")); });
  EXPECT_THAT(impostor, HasSubstr("identity certificate " +
                                  (material().impostor / "operator/cert.pem").string() +
                                  " is not accepted by identity CA"));
  // A certificate the CA trusts with permissions granting another subject (Cyclone: "Subject
  // name is invalid").
  const auto swapped =
      std::filesystem::temp_directory_path() / ("handpick-sec-swap-" + std::to_string(getpid()));
  std::filesystem::remove_all(swapped);
  std::filesystem::copy(material().ours, swapped, std::filesystem::copy_options::recursive);
  std::filesystem::copy_file(swapped / "robot/permissions.p7s",
                             swapped / "operator/permissions.p7s",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string ungranted =
      ErrorOf([&] { dds::MakeParticipant(SecureFlags(TestDomain(4), swapped, "operator")); });
  EXPECT_THAT(ungranted, HasSubstr("do not grant subject 'CN=operator,O=handpick'"));
  std::filesystem::remove_all(swapped);
}

TEST_F(SecuritySetupTest, TheMonitorIdentityCannotCreateACommandWriter) {
  const dds::Participant monitor =
      dds::MakeParticipant(SecureFlags(TestDomain(5), material().ours, "monitor"));
  try {
    dds::Writer<handpick_OperatorCommand> commands(monitor);
    FAIL() << "the monitor identity created a command writer";
  } catch (const dds::DdsError& e) {
    EXPECT_EQ(e.code(), DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) << e.what();
  }
  EXPECT_THAT(
      dds::DescribeEndpointRefusal(monitor.handle(), "handpick_operator_command",
                                   dds::EndpointKind::kWriter),
      HasSubstr(
          "permissions of identity 'monitor' do not allow publishing handpick_operator_command"));
  // What the monitor is for still works.
  EXPECT_NO_THROW(dds::Reader<handpick_RobotStatus> status(monitor));
  EXPECT_NO_THROW(dds::Reader<handpick_OperatorCommand> commands(monitor));
}

TEST_F(SecuritySetupTest, EachIdentityMayCreateExactlyItsOwnWriters) {
  const dds::Participant op =
      dds::MakeParticipant(SecureFlags(TestDomain(6), material().ours, "operator"));
  EXPECT_NO_THROW(dds::Writer<handpick_OperatorCommand> commands(op));
  EXPECT_NO_THROW(dds::Writer<handpick_TargetPose> targets(op));
  EXPECT_THROW(dds::Writer<handpick_RobotStatus> status(op), dds::DdsError);
  const dds::Participant robot =
      dds::MakeParticipant(SecureFlags(TestDomain(7), material().ours, "robot"));
  EXPECT_NO_THROW(dds::Writer<handpick_RobotStatus> status(robot));
  EXPECT_THROW(dds::Writer<handpick_OperatorCommand> commands(robot), dds::DdsError);
}

TEST(SecurityRefusalLogTest, CycloneRefusalsAreExplainedAndOtherMessagesAreNot) {
  // Messages as Cyclone 0.10.2 logs them (header removed).
  EXPECT_THAT(dds::ExplainSecurityRefusal(
                  "Begin handshake reply failed: Certificate not valid: error: unable to get local "
                  "issuer certificate; subject: /O=handpick/CN=robot(code: 200)\n"),
              HasSubstr("refused peer '/O=handpick/CN=robot': its certificate is not issued by "
                        "this program's identity CA"));
  EXPECT_THAT(dds::ExplainSecurityRefusal("Process handshake request failed: bad signature\n"),
              HasSubstr("(Cyclone: Process handshake request failed: bad signature)"));
  EXPECT_EQ(dds::ExplainSecurityRefusal("malformed packet received from vendor 1.16\n"), "");
  // Logged normally while two secure participants start their handshake.
  EXPECT_EQ(dds::ExplainSecurityRefusal("Remote secure participant 1:2:3:1c1 not allowed\n"), "");
}

TEST(WireScanTest, ANameIsInsideItsElementWhenEitherTagSurvivesAFragmentCut) {
  const std::string name = "handpick_operator_command";
  EXPECT_EQ(CountOutsideElement("<topic>" + name + "</topic>", name, "topic"), 0u);
  // A fragment's headers between one tag and the name: still the element's text.
  EXPECT_EQ(CountOutsideElement("<topic>" + name + "\x15\x05frag</topic>", name, "topic"), 0u);
  EXPECT_EQ(CountOutsideElement("<top\x15\x05frag" + name + "</topic>", name, "topic"), 0u);
  // The name as discovery would carry it (a CDR string), and a name in another element.
  EXPECT_EQ(CountOutsideElement(std::string("\x1a\0\0\0", 4) + name + '\0', name, "topic"), 1u);
  EXPECT_EQ(CountOutsideElement("<partition>" + name + "</partition>", name, "topic"), 1u);
}

}  // namespace
}  // namespace handpick::security_testing
