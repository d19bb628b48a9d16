#pragma once
// Two MPI "nodes" on this machine: two network namespaces joined by a veth
// pair whose ends are both named serene0 (node A 10.77.0.1, node B
// 10.77.0.2). mpirun runs on node A and starts node B's daemon through an rsh
// agent that enters node B's namespace, as ssh would log in to it, so that
// the ranks and daemons reach each other over TCP on that link alone, as on
// a cluster (docs/cli.md, "Across nodes"). Only the file system is shared.
// Needs root and iproute2's `ip netns`: unavailable() says why it could not
// be built.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/task_binary_test.hpp"

namespace serene::testing {

class TwoNodes {
 public:
  // Named after this process, so that test processes can run side by side.
  explicit TwoNodes(const std::filesystem::path& dir)
      : a_("serene_" + std::to_string(getpid()) + "_a"),
        b_("serene_" + std::to_string(getpid()) + "_b"),
        agent_(dir / "node_agent.sh"),
        log_(dir / "two_nodes.log") {
    if (geteuid() != 0) {
      unavailable_ = "creating network namespaces needs root";
      return;
    }
    std::ofstream(agent_) << "#!/bin/sh\n"
                             "# Open MPI's rsh agent: HOST COMMAND... runs COMMAND in HOST's namespace.\n"
                             "case \"$1\" in 10.77.0.1) node=" << a_ << " ;; 10.77.0.2) node=" << b_
                          << " ;; *) echo \"no node $1\" >&2; exit 255 ;; esac\n"
                             "shift\nexec ip netns exec \"$node\" sh -c \"$*\"\n";
    std::filesystem::permissions(agent_, std::filesystem::perms::owner_all);
    // A veth name has at most 15 characters: the pair is named by the pid
    // until each end is in its namespace.
    const std::string veth = "sv" + std::to_string(getpid());
    const std::string setup = "set -e\nip netns add " + a_ + "\nip netns add " + b_ + "\nip link add " + veth +
                              "a type veth peer name " + veth + "b\nip link set " + veth + "a netns " + a_ +
                              "\nip link set " + veth + "b netns " + b_ + "\n" + configure(a_, veth + "a", 1) +
                              configure(b_, veth + "b", 2);
    if (!shell(setup)) {
      const std::string log = slurp(log_);
      unavailable_ = "two network namespaces joined by a veth pair could not be set up: " +
                     log.substr(0, log.find('\n'));
      tear_down();
    }
  }
  TwoNodes(const TwoNodes&) = delete;
  TwoNodes& operator=(const TwoNodes&) = delete;
  ~TwoNodes() { tear_down(); }

  // Empty if the nodes are up, else why not.
  const std::string& unavailable() const { return unavailable_; }

  // `command` over 2 ranks, rank 0 on node A and rank 1 on node B, killed
  // after `limit` seconds. Open MPI over TCP on serene0, each rank unbound
  // (both nodes are this machine's cores), and the daemons' keepalive probes
  // an idle link every second and gives it up after 3 missed probes, where
  // its default takes 8 minutes.
  std::string two_ranks(const std::string& command, int limit = 300) const {
    return "timeout -k 10 " + std::to_string(limit) + " ip netns exec " + a_ + " " + SERENE_MPIEXEC +
           " --allow-run-as-root -n 2 --host 10.77.0.1,10.77.0.2 --bind-to none --mca plm_rsh_agent " +
           agent_.string() +
           " --mca btl tcp,self --mca btl_tcp_if_include serene0 --mca oob_tcp_if_include serene0"
           " --mca oob_tcp_keepalive_time 1 --mca oob_tcp_keepalive_intvl 1 --mca oob_tcp_keepalive_probes 3 " +
           command;
  }

  // A shell command that takes node B's end of the link down.
  std::string cut_link() const { return "ip -n " + b_ + " link set serene0 down"; }

  // Whether node B has no process left within `seconds`: cut off, its daemon
  // stops its rank once its own probes go unanswered.
  bool idle_within(int seconds) const {
    return shell("for _ in $(seq " + std::to_string(seconds * 10) + "); do [ -z \"$(ip netns pids " + b_ +
                 ")\" ] && exit 0; sleep 0.1; done; exit 1");
  }

  // Kills what still runs on node B, as one would on a cut-off node.
  void stop_node_b() const { shell("ip netns pids " + b_ + " | xargs -r kill -KILL; true"); }

 private:
  static std::string configure(const std::string& node, const std::string& veth, int host) {
    return "ip -n " + node + " link set " + veth + " name serene0\nip -n " + node + " addr add 10.77.0." +
           std::to_string(host) + "/24 dev serene0\nip -n " + node + " link set serene0 up\nip -n " + node +
           " link set lo up\n";
  }
  bool shell(const std::string& script) const {
    return std::system(("bash -c '" + script + "' >" + log_.string() + " 2>&1").c_str()) == 0;
  }
  // Whatever still runs in a namespace was started by the test; deleting a
  // namespace deletes its end of the veth pair and so the pair.
  void tear_down() const {
    for (const std::string& node : {a_, b_})
      shell("ip netns pids " + node + " 2>/dev/null | xargs -r kill -KILL; ip netns del " + node + " 2>/dev/null; true");
  }

  std::string a_, b_;
  std::filesystem::path agent_, log_;
  std::string unavailable_;
};

}  // namespace serene::testing
