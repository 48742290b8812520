<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick Cyclone DDS profile: DDS Security (authentication, access control, encryption) on
     Cyclone's default network settings. The files are those of
     deploy/security/make-identities.sh, found through two environment variables:
       HANDPICK_SECURITY_DIR  the directory (identity_ca.pem, permissions_ca.pem, governance.p7s)
       HANDPICK_IDENTITY      this program's identity: operator, robot or monitor
     Use: HANDPICK_SECURITY_DIR=/etc/handpick/security HANDPICK_IDENTITY=robot
          robot_server - -dds-profile deploy/dds/secure.xml
     (every handpick program also reads these two variables as - -dds-security and
     - -dds-identity, checks that the files exist and explains a refusal).
     To combine security with another network profile (wifi-unicast.xml, loopback.xml), select
     that profile and add - -dds-security DIR - -dds-identity NAME: the programs append this same
     Security section to it.
     The plugins are found by their short names (Debian installs them next to libddsc). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <Security>
      <Authentication>
        <Library path="dds_security_auth" initFunction="init_authentication"
                 finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:${HANDPICK_SECURITY_DIR}/identity_ca.pem</IdentityCA>
        <IdentityCertificate>file:${HANDPICK_SECURITY_DIR}/${HANDPICK_IDENTITY}/cert.pem</IdentityCertificate>
        <PrivateKey>file:${HANDPICK_SECURITY_DIR}/${HANDPICK_IDENTITY}/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="dds_security_ac" initFunction="init_access_control"
                 finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:${HANDPICK_SECURITY_DIR}/permissions_ca.pem</PermissionsCA>
        <Governance>file:${HANDPICK_SECURITY_DIR}/governance.p7s</Governance>
        <Permissions>file:${HANDPICK_SECURITY_DIR}/${HANDPICK_IDENTITY}/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="dds_security_crypto" initFunction="init_crypto"
                 finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
