#!/usr/bin/env bash
# Makes the DDS-Security files of a deployment with openssl (README "Security (DDS-Security)").
#
#   deployments/secure/make_keys.sh DEPLOYMENT KEYS_DIR
#       two CAs (identity, permissions) unless KEYS_DIR has them, the signed governance, and per
#       component of DEPLOYMENT a key, a certificate "CN=<name>,O=ajar" and signed permissions:
#       it may publish only the topics of its kind and read those it reads (topics.txt, taken
#       from the nodes' code by topics_from_code.sh; every component also publishes sim/lockstep
#       and reads clock); and the identity ajar_tools (`ajar topics`: reads all, publishes none).
#   deployments/secure/make_keys.sh --identity NAME [--publish "a b"] [--subscribe "c d"] KEYS_DIR
#       one more identity signed by KEYS_DIR's CAs, allowed exactly those topics (tests).
#
# Layout of KEYS_DIR (what components/runtime security.hpp reads):
#   identity_ca.pem permissions_ca.pem governance.xml governance.p7s
#   <name>/key.pem <name>/cert.pem <name>/permissions.xml <name>/permissions.p7s
#   ca_private/   the CAs' private keys: whoever holds them can admit anyone; keep them off the robot
# ECDSA on prime256v1 (Fast DDS's PKI-DH: ECDSA-SHA256 and ECDH), S/MIME signatures in text mode
# (OMG DDS-Security 1.1, 9.4.1.2-3). Topics are the components' default names: a deployment's
# `remap` is not followed. Keys are made, never committed (deployments/secure/keys is ignored).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
days=3650
# Fast DDS reads topic names with the ROS 2 prefix (components/runtime wire_topic_name).
wire() { for t in "$@"; do echo "rt/$t"; done; }
die() { echo "make_keys.sh: $*" >&2; exit 2; }

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

make_cas() {
  local dir="$1"
  mkdir -p "$dir/ca_private"
  chmod 700 "$dir/ca_private"
  for ca in identity permissions; do
    [ -f "$dir/${ca}_ca.pem" ] && continue
    openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca_private/${ca}_ca_key.pem"
    openssl req -new -x509 -sha256 -days "$days" -key "$dir/ca_private/${ca}_ca_key.pem" \
      -subj "/O=ajar/CN=ajar $ca CA" -out "$dir/${ca}_ca.pem"
  done
}

sign() {  # sign IN OUT with the permissions CA of DIR
  openssl smime -sign -text -in "$2" -out "$3" -signer "$1/permissions_ca.pem" \
    -inkey "$1/ca_private/permissions_ca_key.pem"
}

make_governance() {
  local dir="$1"
  # Every domain: the domain is not a security boundary here (tests and `--domain` move runs).
  # Unauthenticated participants are refused; discovery, liveliness, submessages and payloads
  # are encrypted (AES-GCM); every topic needs a grant to be read or written.
  cat > "$dir/governance.xml" <<XML
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>232</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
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
  sign "$dir" "$dir/governance.xml" "$dir/governance.p7s"
}

topic_list() {  # element TOPIC...: <publish> or <subscribe> with the topics, nothing when none
  local element="$1"; shift
  [ $# -gt 0 ] || return 0
  echo "        <$element><topics>"
  for t in "$@"; do echo "          <topic>$t</topic>"; done
  echo "        </topics></$element>"
}

make_identity() {  # DIR NAME "PUBLISH..." "SUBSCRIBE..." (wire names, space separated)
  local dir="$1" name="$2" pub="$3" sub="$4"
  [[ "$name" =~ ^[A-Za-z0-9_.@-]+$ ]] || die "identity '$name': use letters, digits and _ . @ - only"
  local d="$dir/$name"
  mkdir -p "$d"
  openssl ecparam -name prime256v1 -genkey -noout -out "$d/key.pem"
  chmod 600 "$d/key.pem"
  openssl req -new -sha256 -key "$d/key.pem" -subj "/O=ajar/CN=$name" -out "$d/cert.csr"
  openssl x509 -req -sha256 -days "$days" -in "$d/cert.csr" -CA "$dir/identity_ca.pem" \
    -CAkey "$dir/ca_private/identity_ca_key.pem" -set_serial "0x$(openssl rand -hex 8)" -out "$d/cert.pem" 2>/dev/null
  rm -f "$d/cert.csr"
  local from to
  from=$(date -u +%Y-%m-%dT%H:%M:%S -d '-1 day')
  to=$(date -u +%Y-%m-%dT%H:%M:%S -d "+$days days")
  # shellcheck disable=SC2086  # the lists are space separated on purpose
  {
    cat <<XML
<?xml version="1.0" encoding="utf-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$name">
      <subject_name>CN=$name,O=ajar</subject_name>
      <validity><not_before>$from</not_before><not_after>$to</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
XML
    topic_list publish $pub
    topic_list subscribe $sub
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } > "$d/permissions.xml"
  sign "$dir" "$d/permissions.xml" "$d/permissions.p7s"
}

# What KIND publishes or subscribes (publish|subscribe) in topics.txt, as wire names.
kind_topics() {
  local kind="$1" what="$2"
  # shellcheck disable=SC2046
  wire $(awk -v k="$kind" -v w="$what" '$1 == k && $2 == w { for (i = 3; i <= NF; ++i) print $i }' "$here/topics.txt")
}

# Component name and kind of each component of a deployment (protobuf text): the first
# name: and kind: inside each top-level `components {` block.
components_of() {
  awk '
    /^components[[:space:]]*\{/ { inside = 1; depth = 0; name = ""; kind = "" }
    inside {
      line = $0
      if (depth == 1 && name == "" && match(line, /^[[:space:]]*name:[[:space:]]*"[^"]*"/)) { s = substr(line, RSTART, RLENGTH); sub(/^[^"]*"/, "", s); sub(/"$/, "", s); name = s }
      if (depth == 1 && kind == "" && match(line, /^[[:space:]]*kind:[[:space:]]*"[^"]*"/)) { s = substr(line, RSTART, RLENGTH); sub(/^[^"]*"/, "", s); sub(/"$/, "", s); kind = s }
      gsub(/"[^"]*"/, "", line); gsub(/#.*/, "", line)
      depth += gsub(/\{/, "{", line) - gsub(/\}/, "}", line)
      if (depth == 0) { inside = 0; if (name != "") print name, kind }
    }' "$1"
}

command -v openssl >/dev/null || die "openssl is not installed (deployments/install-deps.sh installs it)"

if [ "${1:-}" = "--identity" ]; then
  name="${2:-}"; shift 2 || usage
  pub=""; sub=""
  while [ $# -gt 1 ]; do
    case "$1" in
      --publish) pub="$2"; shift 2 ;;
      --subscribe) sub="$2"; shift 2 ;;
      *) usage ;;
    esac
  done
  [ $# -eq 1 ] && [ -n "$name" ] || usage
  dir="$1"
  [ -f "$dir/ca_private/identity_ca_key.pem" ] || die "$dir has no CAs: make them first (make_keys.sh DEPLOYMENT $dir)"
  # shellcheck disable=SC2086
  make_identity "$dir" "$name" "$(wire $pub | tr '\n' ' ')" "$(wire $sub | tr '\n' ' ')"
  echo "made identity $name in $dir"
  exit 0
fi

[ $# -eq 2 ] || usage
deployment="$1"; dir="$2"
[ -f "$deployment" ] || die "no deployment file $deployment"
mkdir -p "$dir"
make_cas "$dir"
make_governance "$dir"
count=0
while read -r name kind; do
  [ -n "$kind" ] || die "$deployment: component '$name' has no kind"
  grep -q "^$kind publish" "$here/topics.txt" || die "$deployment: component '$name' of kind '$kind': no topics for that kind in $here/topics.txt (add them: topics_from_code.sh)"
  pub="$(kind_topics "$kind" publish) $(wire sim/lockstep)"
  sub="$(kind_topics "$kind" subscribe) $(wire clock)"
  make_identity "$dir" "$name" "$(echo $pub)" "$(echo $sub)"
  count=$((count + 1))
done < <(components_of "$deployment")
[ "$count" -gt 0 ] || die "$deployment: no components found"
make_identity "$dir" ajar_tools "" "rt/*"
echo "made the DDS-Security files of $count components and ajar_tools in $dir"
