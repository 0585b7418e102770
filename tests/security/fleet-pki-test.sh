#!/usr/bin/env bash
# Tests deploy/make-fleet-pki.sh in a fresh temporary folder, with openssl and stat:
# the identities chain to the fleet CA and carry the exact subjects the permissions
# name; the governance and permissions are signed by that CA over exactly the XML
# files; the XML is well-formed and in the element order Fast DDS 2.9 requires;
# keys are mode 600 and never overwritten; a second run reuses the CA; an expired
# identity can be made; bad usage exits 2 naming what is wrong.
#
#   tests/security/fleet-pki-test.sh      (exit 0: every check passed)
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
script=$here/../../deploy/make-fleet-pki.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "fleet-pki-test: FAIL: $*" >&2; exit 1; }
ok() { echo "fleet-pki-test: ok: $*"; }

command -v openssl >/dev/null 2>&1 || fail "openssl is missing; run deploy/install-deps.sh"
[[ -x $script ]] || fail "deploy/make-fleet-pki.sh is missing or not executable"

# run NAME ARGS...: runs the script; its exit code in $rc, its output in $tmp/NAME.{out,err}.
rc=0
run() {
  local name=$1
  shift
  rc=0
  "$script" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err" </dev/null || rc=$?
}
show() { echo "--- stdout:"; cat "$tmp/$1.out"; echo "--- stderr:"; cat "$tmp/$1.err"; } >&2
expect_ok() {  # expect_ok NAME ARGS...
  run "$@"
  if [[ $rc -ne 0 ]]; then
    show "$1"
    fail "run '$1' (${*:2}) exited with $rc, expected 0"
  fi
}
expect_error() {  # expect_error CODE REGEX NAME ARGS...: exit CODE, stderr matches REGEX
  local code=$1 regex=$2
  shift 2
  run "$@"
  if [[ $rc -ne $code ]]; then
    show "$1"
    fail "run '$1' (${*:2}) exited with $rc, expected $code"
  fi
  if ! grep -Eq -- "$regex" "$tmp/$1.err"; then
    show "$1"
    fail "run '$1': stderr does not match /$regex/"
  fi
  grep -q '^make-fleet-pki: ' "$tmp/$1.err" || { show "$1"; fail "run '$1': message lacks the make-fleet-pki: prefix"; }
}

sha() { sha256sum "$1" | cut -d' ' -f1; }
mode() { stat -c %a "$1"; }
subject() { openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'; }

# XML well-formedness: python3, else xmllint, else skipped.
if command -v python3 >/dev/null 2>&1; then
  well_formed() { python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' "$1" 2>&1; }
  xml_checker=python3
elif command -v xmllint >/dev/null 2>&1; then
  well_formed() { xmllint --noout "$1" 2>&1; }
  xml_checker=xmllint
else
  well_formed() { :; }
  xml_checker=''
  echo "fleet-pki-test: note: neither python3 nor xmllint found; the well-formedness check is skipped"
fi

# tokens FILE: one tag (or <tag>text</tag>) a line, whatever the file's layout.
tokens() { tr -d '\r\n' <"$1" | sed -e 's/>[[:space:]]*</>\n</g'; }
# element_order FILE: the names of the elements, in document order, on one line.
element_order() { tokens "$1" | sed -n 's/^<\([a-z_][a-z_]*\).*/\1/p' | tr '\n' ' ' | sed 's/ $//'; }
# leaves FILE: name=text of each element holding text, in document order.
leaves() { tokens "$1" | sed -n 's/^<\([a-z_]*\)>\(.*\)<\/\1>$/\1=\2/p'; }
# allowed_publish FILE: the topics allow_rules let this identity publish.
allowed_publish() {
  tokens "$1" | awk '
    /^<allow_rule>/ { a = 1 }  /^<\/allow_rule>/ { a = 0 }
    /^<publish>/ { p = 1 }     /^<\/publish>/ { p = 0 }
    a && p && /^<topic>/ { t = $0; sub(/^<topic>/, "", t); sub(/<\/topic>$/, "", t); print t }'
}

# check_signed P7S XML CA: the signature is CA's and its content is exactly XML.
check_signed() {
  local p7s=$1 xml=$2 ca=$3 content=$tmp/content
  openssl smime -verify -text -CAfile "$ca" -in "$p7s" -out "$content" 2>"$tmp/smime.err" ||
    fail "$p7s does not verify against $ca: $(cat "$tmp/smime.err")"
  grep -q 'Verification successful' "$tmp/smime.err" || fail "$p7s: no 'Verification successful'"
  # smime -text converts the signed text to CRLF line ends
  cmp -s <(tr -d '\r' <"$content") "$xml" || fail "the content signed in $p7s differs from $xml"
}

# check_identity FLEET NAME: certificate, key and permissions of one identity.
check_identity() {
  local n=$2 d=$1/vehicles/$2 ca=$1/ca/fleet_ca.pem
  local cert=$d/identity.pem key=$d/identity_key.pem
  for file in identity.pem identity_key.pem permissions.xml permissions.p7s; do
    [[ -f $d/$file ]] || fail "$n: $file is missing"
  done
  openssl verify -CAfile "$ca" "$cert" >"$tmp/verify.out" 2>&1 || fail "$n: $(cat "$tmp/verify.out")"
  [[ $(subject "$cert") == "CN=$n,O=gpgstack,C=DE" ]] || fail "$n: subject is '$(subject "$cert")'"
  [[ $(mode "$key") == 600 ]] || fail "$n: identity_key.pem has mode $(mode "$key"), expected 600"
  for file in identity.pem permissions.xml permissions.p7s; do
    [[ $(mode "$d/$file") == 644 ]] || fail "$n: $file has mode $(mode "$d/$file"), expected 644"
  done
  openssl pkey -in "$key" -noout -text 2>/dev/null | grep -q 'ASN1 OID: prime256v1' || fail "$n: key is not EC P-256"
  [[ $(openssl pkey -in "$key" -pubout) == "$(openssl x509 -in "$cert" -noout -pubkey)" ]] ||
    fail "$n: identity_key.pem is not the key of identity.pem"
  openssl x509 -in "$cert" -noout -ext basicConstraints | grep -q 'CA:FALSE' || fail "$n: certificate is not CA:FALSE"
  check_signed "$d/permissions.p7s" "$d/permissions.xml" "$ca"
  [[ -z $xml_checker ]] || well_formed "$d/permissions.xml" >"$tmp/wf.out" || fail "$n: permissions.xml is not well-formed: $(cat "$tmp/wf.out")"
}

# The permissions of NAME in DOMAIN: the element order, the grant's name and subject,
# and the one allow rule (what it may publish; every topic to read), then DENY for
# everything else.
check_permissions_content() {  # FILE NAME vehicle|observer|perception DOMAIN
  local xml=$1 n=$2 kind=$3 dom=$4 publish
  case $kind in
    vehicle) publish="topic=gpgstack/vehicle_parameters/$n
topic=gpgstack/plan/$n
topic=gpgstack/parameter_estimates/$n
topic=gpgstack/telemetry" ;;
    perception) publish="topic=gpgstack/world_state
topic=gpgstack/telemetry" ;;
    *) publish="topic=gpgstack/telemetry" ;;
  esac
  local topics count
  count=$(grep -c '^topic=' <<<"$publish")
  topics=$(printf ' topic%.0s' $(seq "$count"))
  local want="dds permissions grant subject_name validity not_before not_after"
  want+=" allow_rule domains id publish topics$topics subscribe topics topic default"
  [[ $(element_order "$xml") == "$want" ]] ||
    fail "$n: permissions element order is '$(element_order "$xml")', expected '$want'"
  grep -q "<grant name=\"${n}_grant\">" "$xml" || fail "$n: no <grant name=\"${n}_grant\">"
  local leaves_want leaves_got
  leaves_got=$(leaves "$xml" | grep -v -e '^not_before=' -e '^not_after=')
  leaves_want="subject_name=CN=$n,O=gpgstack,C=DE
id=$dom
$publish
topic=*
default=DENY"
  [[ $leaves_got == "$leaves_want" ]] || fail "$n: permissions content is
$leaves_got
expected
$leaves_want"
  leaves "$xml" | grep -Eq '^not_before=[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}$' ||
    fail "$n: not_before is not YYYY-MM-DDTHH:MM:SS"
  leaves "$xml" | grep -Eq '^not_after=[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}$' ||
    fail "$n: not_after is not YYYY-MM-DDTHH:MM:SS"
}

check_governance_content() {  # FILE DOMAIN
  local xml=$1 dom=$2 rule=' topic_rule topic_expression enable_discovery_protection'
  rule+=' enable_liveliness_protection enable_read_access_control enable_write_access_control'
  rule+=' metadata_protection_kind data_protection_kind'
  # Fast DDS 2.9 reads these in exactly this order (the XSD's sequence) and refuses others.
  local want="dds domain_access_rules domain_rule domains id allow_unauthenticated_participants"
  want+=" enable_join_access_control discovery_protection_kind liveliness_protection_kind"
  want+=" rtps_protection_kind topic_access_rules$rule$rule$rule"
  [[ $(element_order "$xml") == "$want" ]] ||
    fail "governance element order is '$(element_order "$xml")', expected '$want'"
  local leaves_want="id=$dom
allow_unauthenticated_participants=false
enable_join_access_control=true
discovery_protection_kind=ENCRYPT
liveliness_protection_kind=NONE
rtps_protection_kind=NONE
topic_expression=gpgstack/vehicle_parameters/*
enable_discovery_protection=true
enable_liveliness_protection=false
enable_read_access_control=true
enable_write_access_control=true
metadata_protection_kind=ENCRYPT
data_protection_kind=ENCRYPT
topic_expression=gpgstack/parameter_estimates/*
enable_discovery_protection=true
enable_liveliness_protection=false
enable_read_access_control=true
enable_write_access_control=true
metadata_protection_kind=ENCRYPT
data_protection_kind=ENCRYPT
topic_expression=*
enable_discovery_protection=false
enable_liveliness_protection=false
enable_read_access_control=false
enable_write_access_control=true
metadata_protection_kind=SIGN
data_protection_kind=NONE"
  [[ $(leaves "$xml") == "$leaves_want" ]] || fail "governance content is
$(leaves "$xml")
expected
$leaves_want"
}

# --- 1. A new fleet: two vehicles and an observer, domain 0 ------------------------------
fleet=$tmp/fleet
ca=$fleet/ca/fleet_ca.pem
expect_ok first --out "$fleet" --vehicles red,green --observers monitor
for n in red green monitor; do
  grep -Eq "^ +(vehicle|observer) +$n +CN=$n,O=gpgstack,C=DE +valid " "$tmp/first.out" ||
    { show first; fail "the summary has no line for $n with its subject and validity"; }
done
grep -q 'DEVELOPMENT keys' "$tmp/first.out" || { show first; fail "no reminder that these are development keys"; }
ok "a fleet of red, green and the observer monitor is made; the summary names each"

[[ -f $ca && -f $fleet/ca/fleet_ca_key.pem ]] || fail "ca/fleet_ca.pem or ca/fleet_ca_key.pem is missing"
[[ $(subject "$ca") == "CN=gpgstack fleet CA,O=gpgstack,C=DE" ]] || fail "CA subject is '$(subject "$ca")'"
openssl x509 -in "$ca" -noout -ext basicConstraints | grep -q 'CA:TRUE' || fail "the CA certificate is not CA:TRUE"
openssl verify -CAfile "$ca" "$ca" >/dev/null 2>&1 || fail "the CA certificate does not verify as self-signed"
[[ $(mode "$fleet/ca/fleet_ca_key.pem") == 600 ]] || fail "the CA key has mode $(mode "$fleet/ca/fleet_ca_key.pem"), expected 600"
[[ $(mode "$ca") == 644 ]] || fail "the CA certificate has mode $(mode "$ca"), expected 644"
openssl pkey -in "$fleet/ca/fleet_ca_key.pem" -noout -text 2>/dev/null | grep -q 'ASN1 OID: prime256v1' ||
  fail "the CA key is not EC P-256"
ca_days=$(( ($(date -u -d "$(openssl x509 -in "$ca" -noout -enddate | cut -d= -f2)" +%s) - $(date -u +%s)) / 86400 ))
((ca_days >= 3640 && ca_days <= 3650)) || fail "a new CA without --days should last 3650 days, lasts $ca_days"
ok "the CA: subject CN=gpgstack fleet CA,O=gpgstack,C=DE, CA:TRUE, EC P-256, key mode 600, 3650 days"

check_signed "$fleet/governance.p7s" "$fleet/governance.xml" "$ca"
[[ -z $xml_checker ]] || well_formed "$fleet/governance.xml" >"$tmp/wf.out" ||
  fail "governance.xml is not well-formed: $(cat "$tmp/wf.out")"
check_governance_content "$fleet/governance.xml" 0
[[ $(mode "$fleet/governance.xml") == 644 && $(mode "$fleet/governance.p7s") == 644 ]] ||
  fail "governance.xml/.p7s are not mode 644"
ok "governance.p7s verifies against the CA over exactly governance.xml; content and element order as required"

for n in red green monitor; do
  check_identity "$fleet" "$n"
done
check_permissions_content "$fleet/vehicles/red/permissions.xml" red vehicle 0
check_permissions_content "$fleet/vehicles/green/permissions.xml" green vehicle 0
check_permissions_content "$fleet/vehicles/monitor/permissions.xml" monitor observer 0
ok "red, green, monitor: identities verify against the CA, subjects exact, keys 600 (EC P-256), permissions signed by the CA"
[[ -z $xml_checker ]] || ok "every XML file is well-formed ($xml_checker)"

[[ $(allowed_publish "$fleet/vehicles/red/permissions.xml") == $'gpgstack/vehicle_parameters/red\ngpgstack/plan/red\ngpgstack/parameter_estimates/red\ngpgstack/telemetry' ]] ||
  fail "red may not publish its own parameters, plans, estimates and telemetry alone: $(allowed_publish "$fleet/vehicles/red/permissions.xml")"
if tokens "$fleet/vehicles/monitor/permissions.xml" | grep -qx '<topic>gpgstack/vehicle_parameters/monitor</topic>'; then
  fail "the observer's permissions name a parameter topic of its own"
fi
[[ $(allowed_publish "$fleet/vehicles/monitor/permissions.xml") == 'gpgstack/telemetry' ]] ||
  fail "the observer's allow rules publish $(allowed_publish "$fleet/vehicles/monitor/permissions.xml")"
ok "red may publish its own parameters, plans, estimates and telemetry; the observer telemetry alone (everything else denied by default)"

# --- 2. Second runs: never overwrite a key, reuse the CA ----------------------------------
ca_sha=$(sha "$ca") ca_key_sha=$(sha "$fleet/ca/fleet_ca_key.pem")
red_key_sha=$(sha "$fleet/vehicles/red/identity_key.pem") red_cert_sha=$(sha "$fleet/vehicles/red/identity.pem")
gov_sha=$(sha "$fleet/governance.xml") gov_p7s_sha=$(sha "$fleet/governance.p7s")

expect_error 1 'vehicles/red/identity_key\.pem' again --out "$fleet" --vehicles blue,red
[[ $(sha "$fleet/vehicles/red/identity_key.pem") == "$red_key_sha" ]] || fail "a refused run changed red's key"
[[ $(sha "$fleet/vehicles/red/identity.pem") == "$red_cert_sha" ]] || fail "a refused run changed red's certificate"
[[ ! -e $fleet/vehicles/blue ]] || fail "a refused run wrote blue before refusing"
[[ $(sha "$ca") == "$ca_sha" ]] || fail "a refused run changed the CA"
ok "a second run naming the existing red exits 1 naming it, before writing anything (red's key unchanged)"

expect_ok add --out "$fleet" --vehicles blue
[[ $(sha "$ca") == "$ca_sha" && $(sha "$fleet/ca/fleet_ca_key.pem") == "$ca_key_sha" ]] ||
  fail "adding a vehicle changed the CA"
[[ $(sha "$fleet/governance.xml") == "$gov_sha" && $(sha "$fleet/governance.p7s") == "$gov_p7s_sha" ]] ||
  fail "adding a vehicle rewrote the governance"
grep -q '(reused)' "$tmp/add.out" || { show add; fail "the summary does not say the CA was reused"; }
check_identity "$fleet" blue
check_permissions_content "$fleet/vehicles/blue/permissions.xml" blue vehicle 0
[[ $(sha "$fleet/vehicles/red/identity_key.pem") == "$red_key_sha" ]] || fail "adding blue changed red's key"
ok "a second run adds blue to the same fleet: same CA file, governance kept, blue verifies against the CA"

# --- 3. An expired identity of the same CA ------------------------------------------------
expect_ok expired --out "$fleet" --vehicles old --not-before 20200101000000Z --not-after 20210101000000Z
old=$fleet/vehicles/old
if openssl verify -CAfile "$ca" "$old/identity.pem" >"$tmp/verify.out" 2>&1; then
  fail "the expired identity verifies"
fi
grep -q 'certificate has expired' "$tmp/verify.out" || fail "the expired identity fails otherwise: $(cat "$tmp/verify.out")"
openssl verify -no_check_time -CAfile "$ca" "$old/identity.pem" >/dev/null 2>&1 ||
  fail "the expired identity does not chain to the fleet CA"
[[ $(openssl x509 -in "$old/identity.pem" -noout -startdate) == 'notBefore=Jan  1 00:00:00 2020 GMT' ]] ||
  fail "expired identity: $(openssl x509 -in "$old/identity.pem" -noout -startdate)"
[[ $(openssl x509 -in "$old/identity.pem" -noout -enddate) == 'notAfter=Jan  1 00:00:00 2021 GMT' ]] ||
  fail "expired identity: $(openssl x509 -in "$old/identity.pem" -noout -enddate)"
grep -q '<not_before>2020-01-01T00:00:00</not_before>' "$old/permissions.xml" || fail "expired grant: wrong not_before"
grep -q '<not_after>2021-01-01T00:00:00</not_after>' "$old/permissions.xml" || fail "expired grant: wrong not_after"
check_signed "$old/permissions.p7s" "$old/permissions.xml" "$ca"
[[ $(sha "$ca") == "$ca_sha" ]] || fail "the expired run changed the CA"
ok "--not-before/--not-after 2020..2021: 'certificate has expired', same CA, grant not_after 2021-01-01T00:00:00"

# --- 4. Another domain, --days, and another CA ----------------------------------------------
expect_error 1 'governance\.xml exists and differs' otherdomain --out "$fleet" --vehicles yellow --domain 7
[[ ! -e $fleet/vehicles/yellow ]] || fail "a refused run (other domain) wrote yellow"
ok "a run with another --domain on the fleet exits 1 (its governance differs) and writes nothing"

fleet7=$tmp/fleet7
expect_ok domain7 --out "$fleet7" --vehicles red --domain 7 --days 30 --fleet 'test fleet'
[[ $(subject "$fleet7/ca/fleet_ca.pem") == "CN=test fleet CA,O=gpgstack,C=DE" ]] ||
  fail "--fleet: CA subject is '$(subject "$fleet7/ca/fleet_ca.pem")'"
check_governance_content "$fleet7/governance.xml" 7
check_signed "$fleet7/governance.p7s" "$fleet7/governance.xml" "$fleet7/ca/fleet_ca.pem"
check_identity "$fleet7" red
check_permissions_content "$fleet7/vehicles/red/permissions.xml" red vehicle 7
left=$(( ($(date -u -d "$(openssl x509 -in "$fleet7/vehicles/red/identity.pem" -noout -enddate | cut -d= -f2)" +%s) - $(date -u +%s)) / 60 ))
((left >= 30 * 1440 - 10 && left <= 30 * 1440 + 1)) || fail "--days 30: the identity lasts $left more minutes"
na=$(leaves "$fleet7/vehicles/red/permissions.xml" | sed -n 's/^not_after=//p')
[[ $(date -u -d "$na" +%s) -eq $(date -u -d "$(openssl x509 -in "$fleet7/vehicles/red/identity.pem" -noout -enddate | cut -d= -f2)" +%s) ]] ||
  fail "--days 30: the grant's not_after $na is not the certificate's"
if openssl verify -CAfile "$ca" "$fleet7/vehicles/red/identity.pem" >/dev/null 2>&1; then
  fail "an identity of another fleet verifies against the first fleet's CA"
fi
if openssl smime -verify -text -CAfile "$ca" -in "$fleet7/vehicles/red/permissions.p7s" >/dev/null 2>&1; then
  fail "permissions signed by another fleet's CA verify against the first fleet's CA"
fi
ok "--domain 7 --days 30 --fleet: ids 7 everywhere, 30 days; the other CA's documents do not verify with the first CA"

# --- 4b. A stack's fleet: perception may publish world states, telemetry may not --------
expect_ok stack --out "$tmp/stack" --vehicles red --observers perception,telemetry
check_permissions_content "$tmp/stack/vehicles/perception/permissions.xml" perception perception 0
check_permissions_content "$tmp/stack/vehicles/telemetry/permissions.xml" telemetry observer 0
expect_ok writers --out "$tmp/writers" --vehicles red --observers replay,monitor --world-writers replay
check_permissions_content "$tmp/writers/vehicles/replay/permissions.xml" replay perception 0
check_permissions_content "$tmp/writers/vehicles/monitor/permissions.xml" monitor observer 0
ok "the observer named perception (or the --world-writers) may publish world states and telemetry, the other observers telemetry alone"

# --- 5. Bad usage: exit 2, naming what is wrong, writing nothing --------------------------
expect_error 2 '--out DIR is required' no_out --vehicles red
expect_error 2 "'Red-1'" bad_name --out "$tmp/bad" --vehicles red,Red-1
expect_error 2 'unknown option --frobnicate' unknown --out "$tmp/bad" --vehicles red --frobnicate
expect_error 2 '--vehicles NAME,... is required' no_vehicles --out "$tmp/bad"
expect_error 2 "name ''" empty_name --out "$tmp/bad" --vehicles red,
expect_error 2 "'x-ray'" bad_observer --out "$tmp/bad" --vehicles red --observers x-ray
expect_error 2 "'red' given twice" twice --out "$tmp/bad" --vehicles red --observers red
expect_error 2 "'red' is not one of the --observers" world_writer_not_observer --out "$tmp/bad" --vehicles red \
  --observers perception --world-writers red
expect_error 2 "bad --domain '233'" bad_domain --out "$tmp/bad" --vehicles red --domain 233
expect_error 2 '--not-before and --not-after' half_window --out "$tmp/bad" --vehicles red --not-before 20200101000000Z
expect_error 2 "'20210231000000Z'" bad_time --out "$tmp/bad" --vehicles red \
  --not-before 20200101000000Z --not-after 20210231000000Z
expect_error 2 'is not before' reversed --out "$tmp/bad" --vehicles red \
  --not-before 20210101000000Z --not-after 20200101000000Z
[[ ! -e $tmp/bad ]] || fail "a run with bad usage wrote $tmp/bad"
ok "bad usage (no --out, Red-1, --frobnicate, no --vehicles, empty or doubled names, bad domain or times): exit 2 naming it"

# --- 6. No openssl: say how to get it -----------------------------------------------------
mkdir "$tmp/bin"
ln -s "$(command -v date)" "$tmp/bin/date"
rc=0
PATH=$tmp/bin "$BASH" "$script" --out "$tmp/noopenssl" --vehicles red >"$tmp/noopenssl.out" 2>"$tmp/noopenssl.err" || rc=$?
if [[ $rc -ne 1 ]] || ! grep -q 'deploy/install-deps.sh' "$tmp/noopenssl.err"; then
  show noopenssl
  fail "without openssl: exit $rc, expected 1 and a pointer to deploy/install-deps.sh"
fi
ok "without openssl it exits 1 and says to run deploy/install-deps.sh"

echo "fleet-pki-test: all checks passed"
