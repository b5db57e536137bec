#include "test_hosts.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "launcher.hpp"
#include "mrp/input_error.hpp"
#include "mrp/logging.hpp"

namespace mrp::runner {

namespace fs = std::filesystem;

namespace {

/// Runs `argv` (found on PATH) with `input` on its stdin, inside network namespace `ns` if
/// given; throws std::runtime_error with its first line of errors if it fails.
void runTool(const std::vector<std::string>& argv, const std::string& input,
             const std::string& ns = "", std::string* output = nullptr) {
  int in[2], out[2];
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(in[0], STDIN_FILENO);
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(out[1], STDERR_FILENO);
    ::close(in[1]);
    ::close(out[0]);
    if (!ns.empty() && !TestHosts::tryEnter(ns)) ::_exit(126);
    std::vector<char*> args;
    for (const auto& a : argv)
      args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  std::size_t written = 0;
  while (written < input.size()) {
    const ssize_t n = ::write(in[1], input.data() + written, input.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (output != nullptr) *output = text;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string command;
    for (const auto& a : argv)
      command += (command.empty() ? "" : " ") + a;
    throw std::runtime_error(command + (ns.empty() ? "" : " in " + ns) +
                             " failed: " + text.substr(0, text.find('\n')));
  }
}

bool onPath(const std::string& tool) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/sbin", "/bin", "/usr/local/sbin"}) {
    if (::access((std::string(dir) + "/" + tool).c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::vector<std::string> existingNamespaces() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/run/netns", ec))
    names.push_back(e.path().filename().string());
  return names;
}

void removeNamespaces(const std::vector<std::string>& names) {
  if (names.empty()) return;
  std::string batch;
  for (const auto& n : names)
    batch += "netns del " + n + "\n";
  // -force: go on past one that is already gone.
  runTool({"ip", "-force", "-batch", "-"}, batch);
}

ino_t inodeOf(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

/// A locally administered MAC address from an IPv4 address: 02:00 and its four bytes.
std::string macOf(const std::string& ipv4) {
  unsigned b[4] = {0, 0, 0, 0};
  std::sscanf(ipv4.c_str(), "%u.%u.%u.%u", &b[0], &b[1], &b[2], &b[3]);
  char mac[18];
  std::snprintf(mac, sizeof mac, "02:00:%02x:%02x:%02x:%02x", b[0] & 0xff, b[1] & 0xff, b[2] & 0xff,
                b[3] & 0xff);
  return mac;
}

/// Datagrams the host's nftables rules dropped so far (0 without rules).
long long droppedBy(const std::string& ns) {
  std::string text;
  try {
    runTool({"nft", "-j", "list", "table", "inet", "mrp"}, "", ns, &text);
  } catch (const std::exception&) {
    return 0;  // no table: no rules were ever needed
  }
  long long dropped = 0;
  const auto json = nlohmann::json::parse(text, nullptr, false);
  if (!json.is_object()) return 0;
  for (const auto& item : json.value("nftables", nlohmann::json::array())) {
    if (!item.contains("rule")) continue;
    for (const auto& e : item["rule"].value("expr", nlohmann::json::array()))
      if (e.contains("counter")) dropped += e["counter"].value("packets", 0LL);
  }
  return dropped;
}

}  // namespace

std::string hostRules(double loss, const std::vector<std::string>& cut_off) {
  std::string set;
  for (const auto& a : cut_off)
    set += (set.empty() ? "" : ", ") + a;
  std::ostringstream out;
  out << "table inet mrp {\n"
      << "  chain egress {\n    type filter hook output priority 0; policy accept;\n";
  if (!set.empty()) out << "    ip daddr { " << set << " } counter drop\n";
  // The kernel's random numbers cannot be seeded: loss here reproduces in rate, not in which
  // datagrams (docs/networking.md).
  if (loss > 0.0) {
    constexpr long kScale = 1000000;
    out << "    meta l4proto udp numgen random mod " << kScale << " < "
        << static_cast<long>(loss * static_cast<double>(kScale) + 0.5) << " counter drop\n";
  }
  out << "  }\n  chain ingress {\n    type filter hook input priority 0; policy accept;\n";
  if (!set.empty()) out << "    ip saddr { " << set << " } counter drop\n";
  out << "  }\n}\n";
  return out.str();
}

std::vector<std::string> staleNamespaces(const std::vector<std::string>& namespaces,
                                         int own_domain) {
  std::vector<std::string> stale;
  for (const auto& name : namespaces) {
    int domain = -1;
    char dash = 0;
    if (std::sscanf(name.c_str(), "mrp%d%c", &domain, &dash) != 2 || dash != '-') continue;
    bool gone = domain == own_domain;
    if (!gone) {
      const int fd = ::open(domainLockPath(domain).c_str(), O_RDWR | O_CLOEXEC);
      // No lock file, or a free lock: no run holds that domain.
      gone = fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) == 0;
      if (fd >= 0) ::close(fd);
    }
    if (gone) stale.push_back(name);
  }
  return stale;
}

TestHosts::TestHosts(HostPlan plan) : plan_(std::move(plan)) {
  if (::geteuid() != 0)
    throw InputError("--hosts netns: needs root (network namespaces, veth pairs, nftables)");
  for (const char* tool : {"ip", "nft"})
    if (!onPath(tool))
      throw InputError(std::string("--hosts netns: '") + tool +
                       "' not found (apt-get install iproute2 nftables)");
  if (plan_.robots.size() > HostPlan::kMaxRobots)
    throw InputError("--hosts netns: at most " + std::to_string(HostPlan::kMaxRobots) +
                     " robots on one test LAN");
  removeNamespaces(staleNamespaces(existingNamespaces(), plan_.domain));
  const std::vector<std::string> hosts = plan_.hostNamespaces();
  std::string add = "netns add " + plan_.lanNamespace() + "\n";
  for (const auto& h : hosts)
    add += "netns add " + h + "\n";
  runTool({"ip", "-batch", "-"}, add);
  // Snooping off: the bridge floods multicast to every port, as a plain switch does.
  std::string lan = "link add br0 type bridge mcast_snooping 0\nlink set br0 up\n";
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    const std::string port = "h" + std::to_string(i);
    lan += "link add " + port + " type veth peer name eth0 netns " + hosts[i] + "\n" + "link set " +
           port + " master br0\nlink set " + port + " up\n";
  }
  runTool({"ip", "-n", plan_.lanNamespace(), "-batch", "-"}, lan);
  std::vector<std::string> addresses;
  for (const RobotId r : plan_.robots)
    addresses.push_back(plan_.addressOf(r));
  for (const HostRole role : {HostRole::Runner, HostRole::Coordinator, HostRole::DiscoveryServer})
    addresses.push_back(plan_.addressOf(role));
  // Every host knows every other's MAC address from the start: the kernel's ARP table is one
  // for all namespaces, and N hosts learning N - 1 neighbours each overflowed its default 1024
  // entries at N = 50 ("neighbor table overflow", sends failing with ENOBUFS). Permanent
  // entries do not count against that limit.
  std::string neighbours;
  for (const std::string& a : addresses)
    neighbours += "neigh replace " + a + " lladdr " + macOf(a) + " dev eth0 nud permanent\n";
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    // Multicast needs a route: RTPS discovery announces to 239.255.0.1.
    runTool({"ip", "-n", hosts[i], "-batch", "-"},
            "link set lo up\nlink set eth0 address " + macOf(addresses[i]) + "\naddr add " +
                addresses[i] + "/24 dev eth0\nlink set eth0 up\n" +
                "route add 224.0.0.0/4 dev eth0\n" + neighbours);
  }
  spdlog::info("test hosts: {} namespaces on LAN {}0/24", hosts.size() + 1, plan_.subnet());
}

TestHosts::~TestHosts() {
  std::vector<std::string> names = plan_.hostNamespaces();
  names.push_back(plan_.lanNamespace());
  try {
    removeNamespaces(names);
  } catch (const std::exception& e) {
    spdlog::warn("test hosts: {}", e.what());
  }
}

bool TestHosts::tryEnter(const std::string& ns) noexcept {
  const int fd = ::open(pathOf(ns).c_str(), O_RDONLY | O_CLOEXEC);
  const bool entered = fd >= 0 && ::setns(fd, CLONE_NEWNET) == 0;
  if (fd >= 0) ::close(fd);
  return entered;
}

void TestHosts::enter(const std::string& ns) {
  if (!tryEnter(ns)) throw std::runtime_error("cannot enter network namespace " + ns);
}

void TestHosts::setRules(RobotId robot, double loss, const std::vector<std::string>& cut_off) {
  const std::string ns = plan_.namespaceOf(robot);
  // The counters go with the table: keep what they counted.
  if (has_rules_[robot]) dropped_before_[robot] += droppedBy(ns);
  // Declaring the table first makes the delete safe when there is none yet.
  std::string script = "table inet mrp {}\ndelete table inet mrp\n";
  if (loss > 0.0 || !cut_off.empty()) script += hostRules(loss, cut_off);
  runTool({"nft", "-f", "-"}, script, ns);
  has_rules_[robot] = loss > 0.0 || !cut_off.empty();
}

void TestHosts::setLink(RobotId robot, bool up) {
  runTool({"ip", "-batch", "-"},
          up ? "link set eth0 up\nroute replace 224.0.0.0/4 dev eth0\n" : "link set eth0 down\n",
          plan_.namespaceOf(robot));
}

int TestHosts::crash(RobotId robot) {
  const ino_t ns = inodeOf(pathOf(plan_.namespaceOf(robot)));
  int killed = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (ns != 0 && inodeOf(e.path() / "ns" / "net") == ns) {
      ::kill(std::stoi(pid), SIGKILL);
      ++killed;
    }
  }
  return killed;
}

nlohmann::json TestHosts::counters() const {
  nlohmann::json out = nlohmann::json::object();
  for (const RobotId r : plan_.robots) {
    std::string snmp;
    try {
      runTool({"cat", "/proc/net/snmp"}, "", plan_.namespaceOf(r), &snmp);
    } catch (const std::exception&) {
      continue;
    }
    // The Udp lines: a header of names, then the values.
    std::istringstream lines(snmp);
    std::string line, names;
    nlohmann::json udp = nlohmann::json::object();
    while (std::getline(lines, line)) {
      if (line.rfind("Udp: ", 0) != 0) continue;
      if (names.empty()) {
        names = line;
        continue;
      }
      std::istringstream k(names.substr(5)), v(line.substr(5));
      std::string key;
      long long value = 0;
      while (k >> key && v >> value)
        udp[key] = value;
      break;
    }
    const auto before = dropped_before_.find(r);
    udp["nft_dropped"] =
        droppedBy(plan_.namespaceOf(r)) + (before != dropped_before_.end() ? before->second : 0);
    out[std::to_string(r)] = udp;
  }
  return out;
}

}  // namespace mrp::runner
