#!/usr/bin/env bash
# Makes a development fleet PKI for DDS Security (PKI-DH authentication,
# Access-Permissions access control, AES-GCM-GMAC crypto) with openssl: one
# fleet CA, used as both the identity CA and the permissions CA; a signed
# governance document; per vehicle an EC P-256 identity and its signed
# permissions document. For development and tests only: the keys are not
# encrypted.
#
#   deploy/make-fleet-pki.sh --out DIR --vehicles red,green[,...] [--observers NAME,...]
#       [--world-writers NAME,...]
#       [--domain N] [--days N] [--not-before YYYYMMDDHHMMSSZ --not-after YYYYMMDDHHMMSSZ]
#       [--fleet NAME]
#
# Options:
#   --out DIR              the fleet folder (made when absent); layout:
#                            ca/fleet_ca.pem, ca/fleet_ca_key.pem   the fleet CA
#                            ca/openssl-ca.cnf, ca/index.txt, ...   its openssl ca database
#                            governance.xml, governance.p7s
#                            vehicles/V/identity.pem, identity_key.pem,
#                                       permissions.xml, permissions.p7s
#   --vehicles V,...       the vehicles: each may publish its own topics
#                          gpgstack/vehicle_parameters/V, gpgstack/plan/V and
#                          gpgstack/parameter_estimates/V (and telemetry), and read
#                          every topic
#   --observers NAME,...   identities that may read every topic and publish telemetry
#                          only (a fleet monitor, telemetry); same files under
#                          vehicles/NAME/
#   --world-writers NAME,...   the observers that may also publish world states
#                          (perception; default: the observer named perception, if any)
#   --domain N             the DDS domain the governance and permissions cover (0..232,
#                          default 0)
#   --days N               validity of the certificates and grants made by this run,
#                          from now (default 365; a new CA: --days when given, else 3650)
#   --not-before T --not-after T   instead of --days: the validity (UTC,
#                          YYYYMMDDHHMMSSZ) of this run's identities and their grants,
#                          e.g. 20200101000000Z and 20210101000000Z for an expired one
#   --fleet NAME           names a new CA "CN=NAME CA,O=gpgstack,C=DE" (default:
#                          gpgstack fleet)
#
# Names: [a-z][a-z0-9_]{0,30}; subjects are CN=NAME,O=gpgstack,C=DE (no spaces after
# the commas: the only form both Cyclone DDS and Fast DDS accept in permissions).
# Never overwrites a key: when DIR/ca/fleet_ca_key.pem exists the CA is reused (so a
# second run adds identities to the same fleet), and a requested name whose
# identity_key.pem exists ends the run with exit 1 before anything is written. The
# governance is written only when absent (or identical). "From now" starts 5 minutes
# ago, for clocks that are a little behind. Exit codes: 0 done, 1 failure, 2 bad usage.
set -euo pipefail

prog=make-fleet-pki
die() { echo "$prog: $*" >&2; exit 1; }
usage_error() { echo "$prog: $* (see --help)" >&2; exit 2; }
usage() { sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "${BASH_SOURCE[0]}"; }

out='' vehicles_arg='' observers_arg='' world_writers_arg='' domain=0 days='' not_before='' not_after='' fleet=''
have_vehicles=0 have_fleet=0 have_world_writers=0
while [[ $# -gt 0 ]]; do
  opt=$1 val='' has_val=0
  if [[ $opt == --*=* ]]; then
    val=${opt#*=} opt=${opt%%=*} has_val=1
  fi
  case $opt in
    -h|--help) usage; exit 0 ;;
    --out|--vehicles|--observers|--world-writers|--domain|--days|--not-before|--not-after|--fleet)
      if ((!has_val)); then
        [[ $# -ge 2 ]] || usage_error "$opt needs a value"
        val=$2
        shift
      fi
      case $opt in
        --out) out=$val ;;
        --vehicles) vehicles_arg=$val have_vehicles=1 ;;
        --observers) observers_arg=$val ;;
        --world-writers) world_writers_arg=$val have_world_writers=1 ;;
        --domain) domain=$val ;;
        --days) days=$val ;;
        --not-before) not_before=$val ;;
        --not-after) not_after=$val ;;
        --fleet) fleet=$val have_fleet=1 ;;
      esac
      ;;
    -*) usage_error "unknown option $opt" ;;
    *) usage_error "unexpected argument '$opt'" ;;
  esac
  shift
done

# --- Usage checks (exit 2) ---------------------------------------------------------
[[ -n $out ]] || usage_error "--out DIR is required"
((have_vehicles)) || usage_error "--vehicles NAME,... is required"
[[ -n $vehicles_arg ]] || usage_error "--vehicles needs at least one name"

name_re='^[a-z][a-z0-9_]{0,30}$'
names=() kinds=()
add_names() {  # add_names KIND LIST
  local kind=$1 list=$2 n existing
  local -a items
  # The extra comma keeps an empty last item ("red," is refused, not read as "red").
  IFS=, read -r -a items <<<"$list,"
  for n in "${items[@]}"; do
    [[ $n =~ $name_re ]] || usage_error "bad $kind name '$n' (want [a-z][a-z0-9_]{0,30})"
    for existing in "${names[@]}"; do
      [[ $existing != "$n" ]] || usage_error "name '$n' given twice"
    done
    names+=("$n")
    kinds+=("${kind%s}")
  done
}
add_names vehicles "$vehicles_arg"
[[ -z $observers_arg ]] || add_names observers "$observers_arg"
# The observers that may publish world states.
world_writers=()
if ((have_world_writers)); then
  IFS=, read -r -a world_writers <<<"$world_writers_arg"
  for w in "${world_writers[@]}"; do
    [[ ",$observers_arg," == *",$w,"* ]] || usage_error "--world-writers: '$w' is not one of the --observers"
  done
elif [[ ",$observers_arg," == *",perception,"* ]]; then
  world_writers=(perception)
fi

if ! [[ $domain =~ ^[0-9]{1,3}$ ]] || ((10#$domain > 232)); then
  usage_error "bad --domain '$domain' (want 0..232)"
fi
domain=$((10#$domain))

if [[ -n $days ]]; then
  if ! [[ $days =~ ^[0-9]{1,5}$ ]] || ((10#$days < 1 || 10#$days > 36500)); then
    usage_error "bad --days '$days' (want 1..36500)"
  fi
  days=$((10#$days))
fi

if [[ -n $fleet ]] || ((have_fleet)); then
  [[ $fleet =~ ^[A-Za-z0-9][A-Za-z0-9\ ._-]{0,50}$ ]] ||
    usage_error "bad --fleet '$fleet' (letters, digits, space, . _ -; at most 51)"
else
  fleet='gpgstack fleet'
fi

# to_epoch YYYYMMDDHHMMSSZ: seconds since 1970 (UTC), or nothing for an invalid time.
to_epoch() {
  local t=$1 s
  [[ $t =~ ^[0-9]{14}Z$ ]] || return 0
  s=$(date -u -d "${t:0:4}-${t:4:2}-${t:6:2} ${t:8:2}:${t:10:2}:${t:12:2}" +%s 2>/dev/null) || return 0
  # date normalises some impossible times (24:00:00); refuse what does not round-trip
  [[ $(date -u -d "@$s" +%Y%m%d%H%M%SZ) == "$t" ]] && echo "$s"
  return 0
}

now=$(date -u +%s)
start=$((now - 300))
if [[ -n $not_before || -n $not_after ]]; then
  [[ -n $not_before && -n $not_after ]] || usage_error "--not-before and --not-after go together"
  start=$(to_epoch "$not_before")
  [[ -n $start ]] || usage_error "bad --not-before '$not_before' (want YYYYMMDDHHMMSSZ, UTC)"
  end=$(to_epoch "$not_after")
  [[ -n $end ]] || usage_error "bad --not-after '$not_after' (want YYYYMMDDHHMMSSZ, UTC)"
  ((start < end)) || usage_error "--not-before $not_before is not before --not-after $not_after"
else
  end=$((now + ${days:-365} * 86400))
fi
# Cyclone DDS 0.10 refuses grant dates outside the years 1970..2262.
for t in "$start" "$end"; do
  y=$(date -u -d "@$t" +%Y)
  ((10#$y >= 1970 && 10#$y <= 2262)) || usage_error "validity year $y is outside 1970..2262 (Cyclone DDS refuses it)"
done

# --- Failure checks before writing anything (exit 1) -------------------------------
command -v openssl >/dev/null 2>&1 ||
  die "openssl not found; run deploy/install-deps.sh"

if [[ -e $out && ! -d $out ]]; then die "--out $out exists and is not a folder"; fi
ca_dir=$out/ca
ca_cert=$ca_dir/fleet_ca.pem
ca_key=$ca_dir/fleet_ca_key.pem
reuse_ca=0
if [[ -e $ca_key ]]; then
  [[ -f $ca_cert ]] || die "$ca_key exists but $ca_cert does not; refusing to make a new CA over that key"
  ca_pub=$(openssl pkey -in "$ca_key" -pubout 2>/dev/null) || die "cannot read the CA key $ca_key"
  cert_pub=$(openssl x509 -in "$ca_cert" -noout -pubkey 2>/dev/null) || die "cannot read the CA certificate $ca_cert"
  [[ $ca_pub == "$cert_pub" ]] || die "$ca_cert does not belong to the key $ca_key"
  reuse_ca=1
elif [[ -e $ca_cert ]]; then
  die "$ca_cert exists without its key $ca_key; refusing to overwrite the CA"
fi

taken=()
for n in "${names[@]}"; do
  [[ ! -e $out/vehicles/$n/identity_key.pem ]] || taken+=("$out/vehicles/$n/identity_key.pem")
done
if [[ ${#taken[@]} -gt 0 ]]; then
  names_taken=$(printf '%s, ' "${taken[@]}")
  die "refusing to overwrite existing keys: ${names_taken%, } (remove them or choose other names)"
fi

# --- Documents ---------------------------------------------------------------------
iso() { date -u -d "@$1" +%Y-%m-%dT%H:%M:%S; }
stamp() { date -u -d "@$1" +%Y%m%d%H%M%SZ; }

# The order of the elements is the XSD's sequence order: Fast DDS 2.9 parses the
# governance (domain_rule and topic_rule children) and the grants (subject_name,
# validity, rules, default) strictly in that order and refuses anything else.
governance_xml() {
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id>$domain</id>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>gpgstack/vehicle_parameters/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>gpgstack/parameter_estimates/*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>false</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
}

# permissions_xml NAME vehicle|observer: one grant; anything it does not allow is
# denied (the default). Who may write what (config/dds/README.md):
#   a car       its own topics: gpgstack/vehicle_parameters/CAR, gpgstack/plan/CAR,
#               gpgstack/parameter_estimates/CAR; telemetry
#   perception  world states (the --world-writers), telemetry
#   observers   telemetry
# and every identity may read every topic.
permissions_xml() {
  local n=$1 kind=$2 topics t w
  if [[ $kind == vehicle ]]; then
    topics=("gpgstack/vehicle_parameters/$n" "gpgstack/plan/$n" "gpgstack/parameter_estimates/$n" gpgstack/telemetry)
  else
    topics=(gpgstack/telemetry)
    for w in "${world_writers[@]}"; do [[ $w != "$n" ]] || topics=(gpgstack/world_state gpgstack/telemetry); done
  fi
  local publish=""
  for t in "${topics[@]}"; do publish+="
            <topic>$t</topic>"; done
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="${n}_grant">
      <subject_name>CN=$n,O=gpgstack,C=DE</subject_name>
      <validity>
        <not_before>$(iso "$start")</not_before>
        <not_after>$(iso "$end")</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id>$domain</id>
        </domains>
        <publish>
          <topics>$publish
          </topics>
        </publish>
        <subscribe>
          <topics>
            <topic>*</topic>
          </topics>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}

# The governance: written only when absent or identical (it is the whole fleet's).
umask 022
mkdir -p "$out"
stage=$(mktemp -d "$out/.$prog.XXXXXX")
trap 'rm -rf "$stage"' EXIT
governance_xml >"$stage/governance.xml"
if [[ -e $out/governance.xml ]] && ! cmp -s "$stage/governance.xml" "$out/governance.xml"; then
  die "$out/governance.xml exists and differs from this run's (another --domain?); refusing to overwrite it"
fi

# run_openssl ARGS...: openssl, quiet when it works, its first error line when not.
run_openssl() {
  local err
  if ! err=$(openssl "$@" 2>&1 >/dev/null); then
    err=$(grep -v -e '^Using configuration' -e '^Check that the request' <<<"$err" | head -n 1)
    die "openssl $1 failed: ${err:-no message}"
  fi
}

new_key() {  # new_key FILE: an EC P-256 key (PKCS#8 PEM), mode 600
  (umask 077 && run_openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 \
    -pkeyopt ec_param_enc:named_curve -out "$1")
  chmod 600 "$1"
}

# --- The CA and its openssl ca database --------------------------------------------
mkdir -p "$ca_dir/issued"
# openssl ca runs in the ca folder, so every path in its configuration is relative
# and the fleet folder can be moved.
cat >"$stage/openssl-ca.cnf" <<'EOF'
# Minimal openssl configuration of the development fleet CA, written by
# deploy/make-fleet-pki.sh. Paths are relative to this folder: run openssl ca here.
[ ca ]
default_ca = fleet_ca

[ fleet_ca ]
dir = .
database = $dir/index.txt
new_certs_dir = $dir/issued
certificate = $dir/fleet_ca.pem
private_key = $dir/fleet_ca_key.pem
serial = $dir/serial
default_md = sha256
policy = fleet_policy
email_in_dn = no
unique_subject = no
copy_extensions = none

# openssl ca builds each subject in this order: C, O, CN, which prints (RFC 2253) as
# CN=NAME,O=gpgstack,C=DE, the subject the permissions name.
[ fleet_policy ]
countryName = supplied
organizationName = supplied
commonName = supplied

[ req ]
distinguished_name = req_dn
prompt = no
string_mask = utf8only

[ req_dn ]

# The fleet CA signs identities and (S/MIME) the governance and permissions.
[ ca_ext ]
basicConstraints = critical, CA:TRUE, pathlen:0
keyUsage = critical, keyCertSign, cRLSign, digitalSignature
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid:always

[ identity_ext ]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid, issuer
EOF
cmp -s "$stage/openssl-ca.cnf" "$ca_dir/openssl-ca.cnf" || mv "$stage/openssl-ca.cnf" "$ca_dir/openssl-ca.cnf"
[[ -e $ca_dir/index.txt ]] || : >"$ca_dir/index.txt"
[[ -e $ca_dir/serial ]] || openssl rand -hex 16 >"$ca_dir/serial"

ca_abs=$(cd "$ca_dir" && pwd)
stage_abs=$(cd "$stage" && pwd)
ca_openssl() { (cd "$ca_abs" && run_openssl "$@"); }

if ((reuse_ca)); then
  ca_note=reused
  if ((have_fleet)); then
    ca_subject=$(openssl x509 -in "$ca_cert" -noout -subject -nameopt RFC2253)
    [[ ${ca_subject#subject=} == "CN=$fleet CA,O=gpgstack,C=DE" ]] ||
      echo "$prog: note: reusing the existing CA ${ca_subject#subject=}; --fleet '$fleet' is ignored" >&2
  fi
else
  ca_note=new
  new_key "$stage/fleet_ca_key.pem"
  ca_openssl req -new -config openssl-ca.cnf -key "$stage_abs/fleet_ca_key.pem" \
    -subj "/C=DE/O=gpgstack/CN=$fleet CA" -out "$stage_abs/fleet_ca.csr"
  ca_start=$((now - 300))
  ca_end=$((now + ${days:-3650} * 86400))
  ca_openssl ca -batch -config openssl-ca.cnf -selfsign -keyfile "$stage_abs/fleet_ca_key.pem" \
    -in "$stage_abs/fleet_ca.csr" -extensions ca_ext -startdate "$(stamp "$ca_start")" \
    -enddate "$(stamp "$ca_end")" -notext -out "$stage_abs/fleet_ca.pem"
  [[ ! -e $ca_key && ! -e $ca_cert ]] || die "the CA appeared in $ca_dir while this ran; stopping"
  mv "$stage/fleet_ca_key.pem" "$ca_key"
  mv "$stage/fleet_ca.pem" "$ca_cert"
  chmod 644 "$ca_cert"
fi

ca_end_epoch=$(date -u -d "$(openssl x509 -in "$ca_cert" -noout -enddate | sed 's/^notAfter=//')" +%s)
if ((end > ca_end_epoch)); then
  echo "$prog: note: the identities outlive the CA (it expires $(iso "$ca_end_epoch")Z)" >&2
fi

# sign FILE.xml FILE.p7s: S/MIME, text, signed by the fleet CA (the permissions CA).
sign() {
  run_openssl smime -sign -text -in "$1" -signer "$ca_cert" -inkey "$ca_key" -out "$2"
  chmod 644 "$2"
}

# verifies FILE.p7s FILE.xml: the signature is the fleet CA's and covers FILE.xml.
verifies() {
  local content
  content=$(openssl smime -verify -text -CAfile "$ca_cert" -in "$1" 2>/dev/null | tr -d '\r') || return 1
  [[ $content == "$(cat "$2")" ]]
}

# --- Governance ----------------------------------------------------------------------
if [[ -e $out/governance.xml ]] && [[ -e $out/governance.p7s ]] &&
  verifies "$out/governance.p7s" "$out/governance.xml"; then
  governance_note=kept
else
  [[ -e $out/governance.xml ]] && governance_note="re-signed" || governance_note=new
  sign "$stage/governance.xml" "$stage/governance.p7s"
  mv "$stage/governance.xml" "$out/governance.xml"
  mv "$stage/governance.p7s" "$out/governance.p7s"
fi

# --- Identities and permissions --------------------------------------------------------
for i in "${!names[@]}"; do
  n=${names[i]} kind=${kinds[i]}
  s=$stage/$n
  mkdir "$s"
  new_key "$s/identity_key.pem"
  ca_openssl req -new -config openssl-ca.cnf -key "$stage_abs/$n/identity_key.pem" \
    -subj "/C=DE/O=gpgstack/CN=$n" -out "$stage_abs/$n/identity.csr"
  ca_openssl ca -batch -config openssl-ca.cnf -cert fleet_ca.pem -keyfile fleet_ca_key.pem \
    -in "$stage_abs/$n/identity.csr" -extensions identity_ext -startdate "$(stamp "$start")" \
    -enddate "$(stamp "$end")" -notext -out "$stage_abs/$n/identity.pem"
  chmod 644 "$s/identity.pem"
  permissions_xml "$n" "$kind" >"$s/permissions.xml"
  sign "$s/permissions.xml" "$s/permissions.p7s"
done

# Everything is made: move it in (never over a key).
summary=()
for i in "${!names[@]}"; do
  n=${names[i]} kind=${kinds[i]}
  d=$out/vehicles/$n
  mkdir -p "$d"
  [[ ! -e $d/identity_key.pem ]] || die "$d/identity_key.pem appeared while this ran; stopping"
  mv "$stage/$n/identity_key.pem" "$d/identity_key.pem"
  for f in identity.pem permissions.xml permissions.p7s; do
    mv -f "$stage/$n/$f" "$d/$f"
  done
  subject=$(openssl x509 -in "$d/identity.pem" -noout -subject -nameopt RFC2253)
  summary+=("$(printf '  %-8s %-12s %-32s valid %sZ .. %sZ' "$kind" "$n" "${subject#subject=}" \
    "$(iso "$start")" "$(iso "$end")")")
done

ca_subject=$(openssl x509 -in "$ca_cert" -noout -subject -nameopt RFC2253)
echo "$prog: fleet $out, domain $domain"
echo "  CA       ($ca_note) ${ca_subject#subject=}, until $(iso "$ca_end_epoch")Z: ca/fleet_ca.pem (identity CA and permissions CA)"
echo "  governance ($governance_note): governance.xml, governance.p7s"
printf '%s\n' "${summary[@]}"
echo "  each in vehicles/NAME/: identity.pem, identity_key.pem, permissions.xml, permissions.p7s"
echo "$prog: these are DEVELOPMENT keys (private keys unencrypted on disk, a CA key next to them): never use them on a real vehicle"
