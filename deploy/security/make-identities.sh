#!/usr/bin/env bash
# Creates the DDS Security files for handpick (Cyclone DDS's builtin plugins, OMG DDS Security 1.1):
# an identity CA, a permissions CA, one identity (certificate + private key) per participant,
# the governance document and one permissions document per identity, both S/MIME-signed by the
# permissions CA. Idempotent: existing files are kept, only missing ones are made.
# See deploy/security/README.md for which files go on which machine and how to revoke.
set -euo pipefail

usage() {
  cat <<'USAGE'
Usage: make-identities.sh --out DIR [--days N] [--org NAME] [--revoke NAME]

Creates (if missing) in DIR:
  identity_ca.pem       identity CA certificate      (every machine)
  permissions_ca.pem    permissions CA certificate   (every machine)
  governance.xml/.p7s   domain rules, signed         (every machine)
  NAME/cert.pem         identity certificate         (the machine of NAME)
  NAME/key.pem          identity private key, 0600   (the machine of NAME only)
  NAME/permissions.xml/.p7s  what NAME may publish/subscribe, signed
  private/              CA private keys (keep offline; never copy to a robot or station)
for NAME in operator, robot, monitor.

Options:
  --out DIR       output directory (created with mode 0700)
  --days N        validity of new certificates and permissions, days (default 365)
  --org NAME      organisation in the subject names (default handpick)
  --revoke NAME   revoke identity NAME: moves DIR/NAME to DIR/revoked/, creates a new
                  permissions CA and re-signs governance and the other identities' permissions,
                  so NAME's old permissions no longer verify anywhere the new
                  permissions_ca.pem is installed. NAME is not re-created by later runs
                  (delete its line from DIR/revoked.txt to allow that).
  -h, --help      this text
USAGE
}

readonly IDENTITIES=(operator robot monitor)
readonly OPERATOR_TOPICS=(handpick_target_pose handpick_gesture_event handpick_operator_command
                          handpick_hand_frame)
readonly ROBOT_TOPICS=(handpick_joint_state handpick_robot_status handpick_harvest_event
                       handpick_fault)
# Every domain id the DDS Security access-control plugin accepts (0..230; handpick allows 0..232).
readonly DOMAIN_MIN=0 DOMAIN_MAX=230

out="" days=365 org="handpick" revoke=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="${2:?--out needs a directory}"; shift 2 ;;
    --days) days="${2:?--days needs a number}"; shift 2 ;;
    --org) org="${2:?--org needs a name}"; shift 2 ;;
    --revoke) revoke="${2:?--revoke needs an identity name}"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "make-identities.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$out" ]] || { echo "make-identities.sh: --out DIR is required (see --help)" >&2; exit 2; }
[[ "$days" =~ ^[1-9][0-9]*$ ]] || { echo "make-identities.sh: --days must be a positive integer" >&2; exit 2; }
[[ "$org" =~ ^[A-Za-z0-9_.-]+$ ]] || { echo "make-identities.sh: --org may only use [A-Za-z0-9_.-]" >&2; exit 2; }
command -v openssl >/dev/null || { echo "make-identities.sh: openssl not found (apt-get install openssl)" >&2; exit 1; }

umask 077
mkdir -p "$out/private"
chmod 0700 "$out" "$out/private"
out="$(cd "$out" && pwd)"
log() { echo "make-identities: $*"; }

subject_of() { echo "/O=$org/CN=$1"; }
# The same name in the RFC 4514 order the permissions document uses.
grant_subject_of() { echo "CN=$1,O=$org"; }

# new_ca NAME: a self-signed EC P-256 CA certificate $out/NAME.pem, key $out/private/NAME.key.
new_ca() {
  local name="$1"
  openssl ecparam -name prime256v1 -genkey -noout -out "$out/private/$name.key"
  openssl req -new -x509 -sha256 -days "$((days * 3))" -key "$out/private/$name.key" \
    -subj "/O=$org/CN=handpick $name" -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" -out "$out/$name.pem" 2>/dev/null
  chmod 0644 "$out/$name.pem"
  log "created $name ($out/$name.pem)"
}

# new_identity NAME: key and certificate signed by the identity CA.
new_identity() {
  local name="$1" dir="$out/$1"
  mkdir -p "$dir"
  chmod 0700 "$dir"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  chmod 0600 "$dir/key.pem"
  openssl req -new -sha256 -key "$dir/key.pem" -subj "$(subject_of "$name")" -out "$dir/cert.csr"
  openssl x509 -req -sha256 -days "$days" -in "$dir/cert.csr" -CA "$out/identity_ca.pem" \
    -CAkey "$out/private/identity_ca.key" -CAcreateserial -CAserial "$out/private/identity_ca.srl" \
    -extfile <(printf 'basicConstraints=CA:FALSE\nkeyUsage=critical,digitalSignature\n') \
    -out "$dir/cert.pem" 2>/dev/null
  rm -f "$dir/cert.csr"
  chmod 0644 "$dir/cert.pem"
  log "created identity $name ($(grant_subject_of "$name"))"
}

# sign XML P7S: S/MIME (text/plain, clear-signed) by the permissions CA, as DDS Security requires.
sign() {
  openssl smime -sign -text -in "$1" -out "$2" -signer "$out/permissions_ca.pem" \
    -inkey "$out/private/permissions_ca.key"
  chmod 0644 "$1" "$2"
}

governance_xml() {
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick governance: only authenticated participants with valid permissions may join;
     discovery, liveliness, every RTPS message and every topic's data and metadata encrypted. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
}

# topics_xml TOPIC...: a <topics> list.
topics_xml() {
  local topic
  printf '          <topics>\n'
  for topic in "$@"; do printf '            <topic>%s</topic>\n' "$topic"; done
  printf '          </topics>\n'
}

# rule_xml publish|subscribe TOPIC...: one rule; partitions are granted explicitly ("*" covers
# the default partition handpick uses), without them Cyclone refuses every endpoint.
rule_xml() {
  local kind="$1"
  shift
  printf '        <%s>\n' "$kind"
  topics_xml "$@"
  printf '          <partitions><partition>*</partition></partitions>\n'
  printf '        </%s>\n' "$kind"
}

# rules_xml NAME: the allow rules of identity NAME.
rules_xml() {
  case "$1" in
    operator) rule_xml publish "${OPERATOR_TOPICS[@]}"; rule_xml subscribe "${ROBOT_TOPICS[@]}" ;;
    robot) rule_xml publish "${ROBOT_TOPICS[@]}"; rule_xml subscribe "${OPERATOR_TOPICS[@]}" ;;
    monitor) rule_xml subscribe "${OPERATOR_TOPICS[@]}" "${ROBOT_TOPICS[@]}" ;;
  esac
}

permissions_xml() {
  local name="$1" not_before not_after
  # An hour back, so a machine whose clock is a little behind accepts the document at once.
  not_before="$(date -u -d "-1 hour" +%Y-%m-%dT%H:%M:%S)"
  not_after="$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)"
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick permissions of identity '$name'; anything not allowed here is denied. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="handpick_$name">
      <subject_name>$(grant_subject_of "$name")</subject_name>
      <validity>
        <not_before>$not_before</not_before>
        <not_after>$not_after</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>$DOMAIN_MIN</min><max>$DOMAIN_MAX</max></id_range></domains>
$(rules_xml "$name")
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
}

is_revoked() { [[ -f "$out/revoked.txt" ]] && grep -qx "$1" "$out/revoked.txt"; }

revoke_identity() {
  local name="$1"
  [[ " ${IDENTITIES[*]} " == *" $name "* ]] || { echo "make-identities.sh: unknown identity '$name' (one of: ${IDENTITIES[*]})" >&2; exit 2; }
  is_revoked "$name" || echo "$name" >>"$out/revoked.txt"
  if [[ -d "$out/$name" ]]; then
    mkdir -p "$out/revoked"
    rm -rf "$out/revoked/$name"
    mv "$out/$name" "$out/revoked/$name"
  fi
  # A new permissions CA: every document signed by the old one (the revoked one's too) stops
  # verifying; governance and the remaining permissions are re-signed below.
  rm -f "$out/permissions_ca.pem" "$out/private/permissions_ca.key" "$out/governance.p7s"
  local other
  for other in "${IDENTITIES[@]}"; do rm -f "$out/$other/permissions.p7s"; done
  log "revoked $name; redistribute permissions_ca.pem, governance.p7s and NAME/permissions.p7s"
}

[[ -z "$revoke" ]] || { [[ -f "$out/permissions_ca.pem" ]] || { echo "make-identities.sh: nothing to revoke in $out (no permissions_ca.pem)" >&2; exit 2; }; revoke_identity "$revoke"; }

[[ -f "$out/identity_ca.pem" && -f "$out/private/identity_ca.key" ]] || new_ca identity_ca
[[ -f "$out/permissions_ca.pem" && -f "$out/private/permissions_ca.key" ]] || new_ca permissions_ca
if [[ ! -f "$out/governance.p7s" ]]; then
  governance_xml >"$out/governance.xml"
  sign "$out/governance.xml" "$out/governance.p7s"
  log "signed governance ($out/governance.p7s)"
fi
for name in "${IDENTITIES[@]}"; do
  if is_revoked "$name"; then log "skipping revoked identity $name"; continue; fi
  [[ -f "$out/$name/cert.pem" && -f "$out/$name/key.pem" ]] || new_identity "$name"
  if [[ ! -f "$out/$name/permissions.p7s" ]]; then
    permissions_xml "$name" >"$out/$name/permissions.xml"
    sign "$out/$name/permissions.xml" "$out/$name/permissions.p7s"
    log "signed permissions of $name"
  fi
done
log "done: $out"
