// bench_parsers: fuzzes the workspace's file loaders and message conversions with a seeded random mutator for a
// fixed budget (issue 21 item 5), and prints per target how many mutated inputs were accepted (and how many of those
// carried a key the mutation added, which a strict loader refuses), rejected with a message, rejected without one,
// crashed or hung. Expected: 0 in those four columns (the exit code says so). Run by ./rossini bench.
//
// Seeds: every cell, robot model, job, AND/OR job and human script in the repository, the human model and the
// OE-DTW references. A mutation is either structural (the YAML tree rebuilt with one node replaced by an odd
// scalar or structure, a map key dropped or added, a sequence element dropped or duplicated, a number scaled)
// or textual (a byte flipped, a line dropped or repeated, syntax characters inserted, the text cut). Each file
// input is loaded in a child process (fork) with a 10 s alarm, so that a crash or a hang is counted and its
// input kept, not fatal to the run. The message conversions (rossini_ros: JointState -> q, CapsuleArray ->
// capsules, PointCloud2 -> points) get random messages in batches, also in children.
//
// Usage: bench_parsers [seconds per target (default 6)] [directory for crashing inputs (default /tmp/rossini_fuzz)]
#include <rossini_cognitive/andor_graph.h>
#include <rossini_cognitive/job.h>
#include <rossini_core/description.h>
#include <rossini_perception/human_monitor.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/point_cloud.h>
#include <rossini_sim/human_script.h>

#include <sensor_msgs/PointCloud2.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kRoot = ROSSINI_SOURCE_DIR;
const std::string kDescription = kRoot + "/rossini_description";

/// Child exit codes.
enum Outcome { kAccepted = 0, kRejected = 1, kNoMessage = 2 };

struct Tally {
  long inputs = 0, accepted = 0, rejected = 0, no_message = 0, crashes = 0, hangs = 0;
  long unknown_key = 0;  ///< accepted although the mutation added the key `fuzz_key` to a map
};

/// Runs `load` in a child; classifies its end. Keeps the input of a crash, a hang or a message-less rejection.
void runChild(const std::function<void()>& load, Tally& t, const std::string& input, const std::string& keep_as) {
  ++t.inputs;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    alarm(10);
    if (!std::freopen("/dev/null", "w", stderr)) std::_Exit(kNoMessage);  // urdfdom prints its own errors
    int code = kAccepted;
    try {
      load();
    } catch (const std::exception& e) {
      code = std::string(e.what()).empty() ? kNoMessage : kRejected;
    } catch (...) {
      code = kNoMessage;
    }
    std::_Exit(code);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  bool keep = false;
  if (WIFSIGNALED(status)) {
    keep = true;
    (WTERMSIG(status) == SIGALRM ? t.hangs : t.crashes)++;
  } else if (WEXITSTATUS(status) == kAccepted) {
    ++t.accepted;
    if (input.find("fuzz_key:") != std::string::npos) {
      ++t.unknown_key;
      keep = true;
    }
  } else if (WEXITSTATUS(status) == kRejected) {
    ++t.rejected;
  } else {
    keep = true;
    ++t.no_message;
  }
  if (keep && !input.empty()) std::ofstream(keep_as) << input;
}

// ------------------------------------------------------------------ mutations

const char* const kOddScalars[] = {"nan",
                                   ".nan",
                                   "-.inf",
                                   ".inf",
                                   "-1",
                                   "0",
                                   "1e308",
                                   "-1e308",
                                   "",
                                   "~",
                                   "null",
                                   "true",
                                   "abc",
                                   "[]",
                                   "{}",
                                   "0x10",
                                   "1.5.2",
                                   "999999999999999999999",
                                   "-0",
                                   "\"\"",
                                   "[1, 2]",
                                   "{a: 1}",
                                   "[[0, 0, 0], [1]]",
                                   "'x'"};

struct TreeMutation {
  std::mt19937& rng;
  int target = -1, index = 0, op = 0;
  YAML::Node odd() {
    const std::string s = kOddScalars[rng() % (sizeof kOddScalars / sizeof *kOddScalars)];
    try {
      return YAML::Load(s);
    } catch (const YAML::Exception&) {
      return YAML::Node(s);
    }
  }
  YAML::Node scalar(const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end && *end == '\0' && !s.empty() && rng() % 2) {
      const double factors[] = {-1.0, 0.0, 1e6, 1e-6, 1.5, -1e9};
      std::ostringstream o;
      o.precision(17);
      o << v * factors[rng() % 6] + (rng() % 3 == 0 ? 0.5 : 0.0);
      return YAML::Node(o.str());
    }
    return odd();
  }
  /// A copy of n with the node numbered `target` (pre-order) mutated by `op`.
  YAML::Node rebuild(const YAML::Node& n) {
    const bool hit = index++ == target;
    if (hit && op == 0) return odd();
    switch (n.Type()) {
      case YAML::NodeType::Map: {
        YAML::Node out(YAML::NodeType::Map);
        const std::size_t drop = n.size() ? rng() % n.size() : 0;
        std::size_t i = 0;
        for (const auto& kv : n) {
          if (!(hit && op == 1 && i == drop)) out[kv.first] = rebuild(kv.second);
          ++i;
        }
        if (hit && op >= 2) out["fuzz_key"] = odd();
        return out;
      }
      case YAML::NodeType::Sequence: {
        YAML::Node out(YAML::NodeType::Sequence);
        const std::size_t pick = n.size() ? rng() % n.size() : 0;
        for (std::size_t i = 0; i < n.size(); ++i) {
          if (hit && op == 1 && i == pick) continue;
          out.push_back(rebuild(n[i]));
          if (hit && op >= 2 && i == pick) out.push_back(YAML::Clone(n[i]));
        }
        return out;
      }
      case YAML::NodeType::Scalar: return hit ? scalar(n.Scalar()) : YAML::Node(n.Scalar());
      default: return hit ? odd() : YAML::Node();
    }
  }
};

int countNodes(const YAML::Node& n) {
  int c = 1;
  if (n.IsMap())
    for (const auto& kv : n) c += countNodes(kv.second);
  if (n.IsSequence())
    for (const auto& e : n) c += countNodes(e);
  return c;
}

std::string mutateTree(const std::string& text, std::mt19937& rng) {
  try {
    const YAML::Node root = YAML::Load(text);
    TreeMutation m{rng};
    m.target = static_cast<int>(rng() % static_cast<unsigned>(countNodes(root)));
    m.op = static_cast<int>(rng() % 3);
    YAML::Emitter out;
    out << m.rebuild(root);
    return out.c_str();
  } catch (const YAML::Exception&) {
    return text;
  }
}

std::string mutateText(std::string s, std::mt19937& rng) {
  if (s.empty()) return "x";
  const std::size_t at = rng() % s.size();
  switch (rng() % 6) {
    case 0: s[at] = static_cast<char>(rng() % 256); break;
    case 1: {  // drop a line
      const std::size_t b = s.rfind('\n', at), e = s.find('\n', at);
      s.erase(b == std::string::npos ? 0 : b,
              e == std::string::npos ? std::string::npos : e - (b == std::string::npos ? 0 : b));
      break;
    }
    case 2: {  // repeat a line
      const std::size_t b = s.rfind('\n', at), e = s.find('\n', at);
      const std::size_t from = b == std::string::npos ? 0 : b;
      s.insert(from, s.substr(from, e == std::string::npos ? std::string::npos : e - from));
      break;
    }
    case 3: {
      const char* const syntax[] = {":",         "[",  "]", "{",  "}", "\t", "&a",  "*a",
                                    "!!binary ", "- ", "#", "\"", "'", ",",  "\n  "};
      s.insert(at, syntax[rng() % 15]);
      break;
    }
    case 4: s.resize(at); break;
    default: s.insert(at, std::string(1 + rng() % 8, ' ')); break;
  }
  return s;
}

std::string readFile(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> filesIn(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Fuzzes one file loader for `budget` seconds: mutated copies of the seeds, written under the seed's own file
/// name (the cell loader checks it) in a scratch directory.
Tally fuzzFiles(const std::string& name, const std::vector<std::string>& seeds,
                const std::function<void(const std::string& path, const std::string& seed)>& load, double budget,
                const std::string& keep_dir, std::mt19937& rng) {
  Tally t;
  const fs::path scratch = fs::temp_directory_path() / ("rossini_fuzz_" + std::to_string(getpid()) + "_" + name);
  fs::create_directories(scratch);
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < budget) {
    const std::string& seed = seeds[rng() % seeds.size()];
    std::string text = readFile(seed);
    const int rounds = 1 + static_cast<int>(rng() % 3);
    for (int r = 0; r < rounds; ++r) text = rng() % 3 ? mutateTree(text, rng) : mutateText(text, rng);
    const std::string path = (scratch / fs::path(seed).filename()).string();
    std::ofstream(path) << text;
    runChild([&]() { load(path, seed); }, t, text,
             keep_dir + "/" + name + "_" + std::to_string(t.inputs) + "_" + fs::path(seed).filename().string());
  }
  fs::remove_all(scratch);
  return t;
}

// ------------------------------------------------------------------ messages

double oddNumber(std::mt19937& rng) {
  const double v[] = {
      0.0, -1.0, 1.0, 1e308, -1e308, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
      0.5, -0.5, 3.0};
  return v[rng() % 10];
}

/// Random messages in batches of 200 per child (`one` returns its Outcome); the child reports its counts through a
/// pipe, and a crash or a hang counts once per batch.
Tally fuzzMessages(const std::function<Outcome(std::mt19937&)>& one, double budget, std::mt19937& rng) {
  Tally t;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < budget) {
    const unsigned batch_seed = static_cast<unsigned>(rng());
    int fd[2];
    if (pipe(fd) != 0) break;
    Tally b;
    runChild(
        [&]() {
          close(fd[0]);
          std::mt19937 r(batch_seed);
          long counts[3] = {0, 0, 0};
          for (int k = 0; k < 200; ++k) ++counts[one(r)];
          if (write(fd[1], counts, sizeof counts) != static_cast<ssize_t>(sizeof counts))
            throw std::runtime_error("pipe");
        },
        b, "", "");
    close(fd[1]);
    long counts[3] = {0, 0, 0};
    if (read(fd[0], counts, sizeof counts) == static_cast<ssize_t>(sizeof counts)) {
      t.accepted += counts[kAccepted];
      t.rejected += counts[kRejected];
      t.no_message += counts[kNoMessage];
      t.inputs += 200;
    } else {
      t.inputs += 1;
    }
    close(fd[0]);
    t.crashes += b.crashes;
    t.hangs += b.hangs;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const double budget = argc > 1 ? std::stod(argv[1]) : 6.0;
  const std::string keep_dir = argc > 2 ? argv[2] : "/tmp/rossini_fuzz";
  fs::create_directories(keep_dir);
  std::mt19937 rng(20261221);
  const auto cells = filesIn(kDescription + "/cells", ".yaml");
  const auto robots = filesIn(kDescription + "/robots", ".yaml");
  std::vector<std::string> jobs, andor;
  for (const auto& f : filesIn(kRoot + "/rossini_cognitive/jobs", ".yaml"))
    (fs::path(f).filename().string().rfind("andor", 0) == 0 ? andor : jobs).push_back(f);
  std::vector<std::string> scripts;
  for (const char* c : {"lab", "datalogic", "schindler", "whirlpool"})
    for (const auto& f : filesIn(kRoot + "/launch/" + c, ".yaml"))
      if (fs::path(f).filename().string().rfind("human_", 0) == 0) scripts.push_back(f);
  std::vector<std::string> references;
  for (const auto& d : fs::directory_iterator(kRoot + "/rossini_perception/data/references"))
    for (const auto& f : filesIn(d.path().string(), ".txt")) references.push_back(f);

  std::vector<std::pair<std::string, Tally>> rows;
  rows.emplace_back(
      "cell (loadCell)",
      fuzzFiles(
          "cell", cells, [](const std::string& p, const std::string&) { rossini_core::loadCell(p, kDescription); },
          budget, keep_dir, rng));
  rows.emplace_back("robot model (loadRobotModelFile)", fuzzFiles(
                                                            "robot", robots,
                                                            [](const std::string& p, const std::string&) {
                                                              rossini_core::loadRobotModelFile(p, kDescription);
                                                            },
                                                            budget, keep_dir, rng));
  rows.emplace_back(
      "human model (loadHumanModel)",
      fuzzFiles(
          "human", {kDescription + "/human/human.yaml"},
          [](const std::string& p, const std::string&) { rossini_core::loadHumanModel(p); }, budget, keep_dir, rng));
  rows.emplace_back("job (loadJob)",
                    fuzzFiles(
                        "job", jobs, [](const std::string& p, const std::string&) { rossini_cognitive::loadJob(p); },
                        budget, keep_dir, rng));
  rows.emplace_back(
      "AND/OR job (loadAndOrJob)",
      fuzzFiles(
          "andor", andor, [](const std::string& p, const std::string&) { rossini_cognitive::loadAndOrJob(p); }, budget,
          keep_dir, rng));
  rows.emplace_back(
      "human script (HumanScript::load)",
      fuzzFiles(
          "script", scripts,
          [](const std::string& p, const std::string& seed) {
            const std::string use_case = fs::path(seed).parent_path().filename().string();
            const auto cell = rossini_core::loadCell(kDescription + "/cells/" + use_case + ".yaml", kDescription);
            rossini_sim::HumanScript::load(p, rossini_sim::HumanScriptContext::fromCell(cell, kDescription));
          },
          budget, keep_dir, rng));
  rows.emplace_back("OE-DTW reference (loadTaskReference)",
                    fuzzFiles(
                        "reference", references,
                        [](const std::string& p, const std::string&) { rossini_perception::loadTaskReference(p); },
                        budget, keep_dir, rng));

  const std::vector<std::string> joint_names{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                             "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  rows.emplace_back("JointState -> q (readJoints)",
                    fuzzMessages(
                        [&](std::mt19937& r) {
                          sensor_msgs::JointState m;
                          const std::size_t n = r() % 9;
                          for (std::size_t i = 0; i < n; ++i)
                            m.name.push_back(r() % 4 ? joint_names[r() % 6] : "other_" + std::to_string(r() % 3));
                          for (std::size_t i = 0, k = r() % 10; i < k; ++i)
                            m.position.push_back(r() % 3 ? 0.1 * static_cast<double>(r() % 30) : oddNumber(r));
                          for (std::size_t i = 0, k = r() % 10; i < k; ++i)
                            m.velocity.push_back(r() % 3 ? 0.0 : oddNumber(r));
                          const auto reading = rossini_ros::readJoints(m, joint_names);
                          if (reading.status != rossini_ros::JointReading::Status::Malformed) return kAccepted;
                          return reading.error.empty() ? kNoMessage : kRejected;
                        },
                        budget, rng));
  rows.emplace_back("CapsuleArray -> capsules (capsulesOf)",
                    fuzzMessages(
                        [&](std::mt19937& r) {
                          rossini_msgs::CapsuleArray a;
                          for (std::size_t i = 0, n = r() % 12; i < n; ++i) {
                            rossini_msgs::Capsule c;
                            c.owner = static_cast<std::uint8_t>(r() % 4);
                            c.a.x = r() % 4 ? 0.1 : oddNumber(r);
                            c.b.z = r() % 4 ? 1.0 : oddNumber(r);
                            c.radius = r() % 4 ? 0.05 : oddNumber(r);
                            c.velocity.x = r() % 4 ? 0.0 : oddNumber(r);
                            a.capsules.push_back(c);
                          }
                          rossini_ros::capsulesOf(
                              a, static_cast<std::uint8_t>(r() % 4));  // converts; the consumers judge the values
                          return kAccepted;
                        },
                        budget, rng));
  rows.emplace_back("PointCloud2 -> points (toWorldPoints)",
                    fuzzMessages(
                        [&](std::mt19937& r) {
                          sensor_msgs::PointCloud2 c;
                          c.header.frame_id = "cam";
                          c.height = r() % 3;
                          c.width = r() % 50;
                          for (const char* f : {"x", "y", "z", "rgb"}) {
                            if (r() % 5 == 0) continue;
                            sensor_msgs::PointField pf;
                            pf.name = f;
                            pf.offset = static_cast<std::uint32_t>(r() % 5 == 0 ? r() % 64 : 4 * c.fields.size());
                            pf.datatype = static_cast<std::uint8_t>(
                                r() % 5 == 0 ? r() % 9 : unsigned{sensor_msgs::PointField::FLOAT32});
                            pf.count = r() % 6 == 0 ? static_cast<std::uint32_t>(r() % 3) : 1u;
                            c.fields.push_back(pf);
                          }
                          c.point_step = static_cast<std::uint32_t>(r() % 4 == 0 ? r() % 40 : 16);
                          c.row_step = static_cast<std::uint32_t>(r() % 4 == 0 ? r() % 2000 : c.point_step * c.width);
                          c.data.resize(r() % 4 == 0 ? r() % 3000 : static_cast<std::size_t>(c.row_step) * c.height);
                          for (auto& byte : c.data) byte = static_cast<std::uint8_t>(r());
                          try {
                            rossini_ros::toWorldPoints(c, Eigen::Isometry3d::Identity(), "fuzz");
                            return kAccepted;
                          } catch (const rossini_ros::CloudError& e) {
                            return std::string(e.what()).empty() ? kNoMessage : kRejected;
                          }
                        },
                        budget, rng));

  std::printf(
      "| target | inputs | accepted | of them with an unknown key | rejected with a message | without a message | "
      "crashes | hangs |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  long bad = 0;
  for (const auto& [name, t] : rows) {
    std::printf("| %s | %ld | %ld | %ld | %ld | %ld | %ld | %ld |\n", name.c_str(), t.inputs, t.accepted, t.unknown_key,
                t.rejected, t.no_message, t.crashes, t.hangs);
    bad += t.no_message + t.crashes + t.hangs;
  }
  std::printf("%.0f s per target, seed 20261221; inputs of crashes, hangs and message-less rejections kept in %s\n",
              budget, keep_dir.c_str());
  return bad == 0 ? 0 : 1;
}
