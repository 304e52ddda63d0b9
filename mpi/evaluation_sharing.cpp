// Learning batches over the ranks: each rank runs evaluations k = rank, rank + size, ...; the
// results travel as bytes (every rank is this same program on the same kind of machine), so every
// rank ends each batch with exactly the evaluations one process would have made.
#include <cstring>
#include <type_traits>

#include "cluster.hpp"

namespace trispace::cluster {

namespace {

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put(const VecX& v) {
    put(static_cast<std::int64_t>(v.size()));
    bytes.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * static_cast<size_t>(v.size()));
  }
  void put(const std::string& s) {
    put(static_cast<std::int64_t>(s.size()));
    bytes += s;
  }
  std::string bytes;
};

class Reader {
 public:
  explicit Reader(const std::string& b) : bytes_(b) {}
  template <typename T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
  }
  void get(VecX& v) {
    std::int64_t n = 0;
    get(n);
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + at_, sizeof(double) * static_cast<size_t>(n));
    at_ += sizeof(double) * static_cast<size_t>(n);
  }
  void get(std::string& s) {
    std::int64_t n = 0;
    get(n);
    s = bytes_.substr(at_, static_cast<size_t>(n));
    at_ += static_cast<size_t>(n);
  }
  bool done() const { return at_ >= bytes_.size(); }

 private:
  const std::string& bytes_;
  size_t at_ = 0;
};

// Every field of an Evaluation, in one order for writing and reading.
template <typename IO, typename E>
void fields(IO&& io, E& e) {
  auto& m = e.metrics;
  io(e.index), io(e.iteration), io(e.theta), io(e.success), io(e.failureReason), io(e.PE), io(e.PC), io(e.PD), io(e.P);
  io(m.rmse), io(m.avgCableForceNorm), io(m.avgDirectNorm), io(m.minManipulability), io(m.minDistance);
  io(m.stepMeanUs), io(m.stepP50Us), io(m.stepP99Us), io(m.stepMaxUs), io(m.steps), io(m.qpFailures);
  io(m.PE), io(m.PC), io(m.PD), io(e.plannedSteps), io(e.wallTimeS);
}

class RankSharing final : public EvaluationSharing {
 public:
  bool evaluatesHere(int k, int) const override { return k % size() == rank(); }
  void share(std::vector<Evaluation>& batch) override {
    Writer w;
    for (size_t k = 0; k < batch.size(); ++k) {
      if (!evaluatesHere(static_cast<int>(k), static_cast<int>(batch.size()))) continue;
      w.put(static_cast<std::int64_t>(k));
      fields([&](const auto& v) { w.put(v); }, batch[k]);
    }
    const std::vector<std::string> parts = allGather(w.bytes);
    for (int r = 0; r < size(); ++r) {
      if (r == rank()) continue;
      Reader in(parts[static_cast<size_t>(r)]);
      while (!in.done()) {
        std::int64_t k = 0;
        in.get(k);
        fields([&](auto& v) { in.get(v); }, batch[static_cast<size_t>(k)]);
      }
    }
  }
};

}  // namespace

std::unique_ptr<EvaluationSharing> makeEvaluationSharing() { return std::make_unique<RankSharing>(); }

}  // namespace trispace::cluster
