#!/usr/bin/env bash
# Makes "hosts" on one machine for the distributed tests (issue 15): one network namespace per
# host, each with a veth link (eth0 inside) to a bridge that lives in a namespace of its own, so
# nothing in the machine's own network changes. Needs root (CAP_NET_ADMIN) and iproute2.
#
#   netns_hosts.sh up PREFIX SUBNET [--no-multicast] HOST...   host i gets SUBNET.i/24 (from 1)
#   netns_hosts.sh down PREFIX                                  deletes every namespace PREFIX*
#   netns_hosts.sh check                                        can namespaces be made here? why not
#   netns_hosts.sh cut PREFIX HOST                              pulls HOST's cable: its bridge port down
#   netns_hosts.sh restore PREFIX HOST                          plugs it in again (port up, carrier back)
#
# Namespaces are named PREFIX<host> and PREFIXbridge; run a command on a host with
# `ip netns exec PREFIX<host> CMD`. --no-multicast: the bridge forwards no multicast frame
# (snooping off, mcast_flood off on every port) and the hosts have no multicast route, so only
# unicast discovery (a Discovery Server) can work.
# Namespaces share /dev/shm: the participants must not use shared memory across them (a
# multi-host deployment's participants do not, see components/runtime/include/ajar/runtime/network.hpp).
set -euo pipefail

die() { echo "netns_hosts.sh: $*" >&2; exit 1; }

check() {
  command -v ip >/dev/null 2>&1 || die "no 'ip' command: install iproute2 (deployments/install-deps.sh does)"
  [ "$(id -u)" -eq 0 ] || die "not root (uid $(id -u)): network namespaces need CAP_NET_ADMIN; run the test as root"
  local probe="ajar_probe_$$"
  ip netns add "$probe" 2>/tmp/ajar_netns_probe.$$ || {
    local why; why=$(cat /tmp/ajar_netns_probe.$$); rm -f /tmp/ajar_netns_probe.$$
    die "cannot make a network namespace ('ip netns add' said: $why); a container needs --privileged or CAP_SYS_ADMIN"
  }
  rm -f /tmp/ajar_netns_probe.$$
  ip netns exec "$probe" ip link add ajar_v0 type veth peer name ajar_v1 2>/dev/null || {
    ip netns del "$probe"; die "cannot make a veth pair inside a namespace (no veth kernel module?)"
  }
  ip netns del "$probe"
}

down() {
  local prefix=$1
  [ -n "$prefix" ] || die "down needs a PREFIX"
  local ns
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}'); do
    case "$ns" in "$prefix"*) ip netns del "$ns" || echo "netns_hosts.sh: could not delete $ns" >&2 ;; esac
  done
}

up() {
  local prefix=$1 subnet=$2; shift 2
  local multicast=1
  if [ "${1:-}" = "--no-multicast" ]; then multicast=0; shift; fi
  [ "$#" -ge 1 ] || die "up needs at least one HOST"
  check
  down "$prefix"
  local br="${prefix}bridge"
  ip netns add "$br"
  ip -n "$br" link set lo up
  ip -n "$br" link add br0 type bridge
  if [ "$multicast" -eq 0 ]; then ip -n "$br" link set br0 type bridge mcast_snooping 0; fi
  ip -n "$br" link set br0 up
  local i=0 host
  for host in "$@"; do
    i=$((i + 1))
    local ns="${prefix}${host}"
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    # Created inside the host's namespace, the far end moved to the bridge's.
    ip -n "$ns" link add eth0 type veth peer name "port$i"
    ip -n "$ns" link set "port$i" netns "$br"
    ip -n "$br" link set "port$i" master br0
    if [ "$multicast" -eq 0 ]; then ip netns exec "$br" bridge link set dev "port$i" mcast_flood off; fi
    ip -n "$br" link set "port$i" up
    ip -n "$ns" addr add "$subnet.$i/24" dev eth0
    ip -n "$ns" link set eth0 up
    if [ "$multicast" -eq 1 ]; then ip -n "$ns" route add 224.0.0.0/4 dev eth0; fi
  done
  # Wait until every host's link is up (carrier through the bridge): a participant made before
  # that finds only loopback among its interfaces, announces 127.0.0.1, and is never heard from
  # the other hosts (seen: the two-host test failed 4 of 4 times when its launches started
  # right after `up`, and passed by hand a second later).
  i=0
  for host in "$@"; do
    i=$((i + 1))
    local ns="${prefix}${host}" tries=0
    until [ "$(ip netns exec "$ns" cat /sys/class/net/eth0/operstate 2>/dev/null)" = "up" ] &&
          ip -n "$ns" -4 addr show dev eth0 | grep -q "inet $subnet.$i/"; do
      tries=$((tries + 1))
      [ "$tries" -le 100 ] || die "host $host: eth0 not up 10 s after it was made"
      sleep 0.1
    done
  done
}

# The bridge's end of HOST's veth (its port), found from eth0's peer index, so HOST itself is not
# touched: its eth0 stays configured (address and routes, the multicast route too) and only loses
# carrier, as when a cable or a switch port fails. (Setting eth0 itself down would make the kernel
# drop its routes, and the multicast route added at `up` would not come back.)
bridge_port() {
  local prefix=$1 host=$2
  local peer
  peer=$(ip -n "${prefix}${host}" -o link show dev eth0 2>/dev/null | sed -n 's/^[0-9]*: eth0@if\([0-9]*\):.*/\1/p')
  [ -n "$peer" ] || die "host $host: no eth0 in namespace ${prefix}${host} (made by 'up'?)"
  local port
  port=$(ip -n "${prefix}bridge" -o link show 2>/dev/null | awk -F': ' -v i="$peer" '$1 == i { sub(/@.*/, "", $2); print $2 }')
  [ -n "$port" ] || die "host $host: its eth0's peer (index $peer) is not in namespace ${prefix}bridge"
  echo "$port"
}

set_link() {
  local prefix=$1 host=$2 state=$3
  local port; port=$(bridge_port "$prefix" "$host")
  ip -n "${prefix}bridge" link set "$port" "$state"
}

case "${1:-}" in
  cut) shift; [ "$#" -eq 2 ] || die "usage: cut PREFIX HOST"; set_link "$1" "$2" down ;;
  restore) shift; [ "$#" -eq 2 ] || die "usage: restore PREFIX HOST"; set_link "$1" "$2" up ;;
  up) shift; [ "$#" -ge 3 ] || die "usage: up PREFIX SUBNET [--no-multicast] HOST..."; up "$@" ;;
  down) shift; [ "$#" -eq 1 ] || die "usage: down PREFIX"; down "$1" ;;
  check) check; echo "network namespaces can be made here" ;;
  *) die "usage: netns_hosts.sh up PREFIX SUBNET [--no-multicast] HOST... | down PREFIX | check | cut|restore PREFIX HOST" ;;
esac
