#include "trispace/io/identification_io.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "csv_cells.hpp"
#include "trispace/base/errors.hpp"

namespace trispace {

namespace {

using csv::parseCell;
using csv::splitCsv;

void readOne(const std::string& path, const Model& model, const IdentificationSettings& settings,
             IdentificationSamples& out) {
  std::ifstream in(path);
  if (!in) throw ConfigError(SourceLocation{path, 0, 0, ""}, "cannot read file");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(SourceLocation{path, 1, 0, ""}, "empty file (expected a log.csv header)");
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](const std::string& name, const std::string& why) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw ConfigError(SourceLocation{path, 1, 0, name}, "no column " + name + ": " + why);
  };
  std::vector<int> qe, tm, ef;
  const int tcol = column("t", "not a log.csv of simulate or run");
  for (int j = 0; j < model.n; ++j)
    qe.push_back(column("qest" + std::to_string(j + 1),
                        "not a log of model " + model.name + " (" + std::to_string(model.n) + " joints)"));
  std::string cables;
  for (const Cable& c : model.cables) cables += (cables.empty() ? "" : ", ") + c.name;
  for (const Cable& c : model.cables) {
    column("f_" + c.name, "not a log of model " + model.name + " (cables " + cables + ")");
    tm.push_back(column("tm_" + c.name, "identification needs the measured tensions (a run with "
                                        "robot.sensors.load_cells on)"));
  }
  for (int j = 0; j < model.p; ++j)
    ef.push_back(column("tau" + std::to_string(model.activeDofs[static_cast<size_t>(j)] + 1), "the active efforts"));
  std::vector<double> t;
  std::vector<VecX> qs, fs, es;
  std::vector<int> lines;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != header.size())
      throw ConfigError(SourceLocation{path, lineNo, 0, ""}, "row has " + std::to_string(cells.size()) +
                                                                 " columns, the header " + std::to_string(header.size()));
    auto get = [&](int c) { return parseCell(cells[static_cast<size_t>(c)], path, lineNo, header[static_cast<size_t>(c)]); };
    VecX f(model.m), q(model.n), e(model.p);
    int missing = 0;
    for (int i = 0; i < model.m; ++i)
      if (!std::isfinite(f[i] = get(tm[static_cast<size_t>(i)]))) ++missing;
    if (missing == model.m) continue;  // no reading this step (step 0 offline)
    if (missing > 0)
      throw ConfigError(SourceLocation{path, lineNo, 0, ""}, "a NaN row: " + std::to_string(missing) + " of the " +
                                                                 std::to_string(model.m) + " measured tensions are missing");
    for (int j = 0; j < model.n; ++j)
      if (!std::isfinite(q[j] = get(qe[static_cast<size_t>(j)])))
        throw ConfigError(SourceLocation{path, lineNo, 0, header[static_cast<size_t>(qe[static_cast<size_t>(j)])]},
                          "a NaN row: the estimate is not finite");
    for (int j = 0; j < model.p; ++j)
      if (!std::isfinite(e[j] = get(ef[static_cast<size_t>(j)])))
        throw ConfigError(SourceLocation{path, lineNo, 0, header[static_cast<size_t>(ef[static_cast<size_t>(j)])]},
                          "a NaN row: the active effort is not finite");
    const double time = get(tcol);
    if (!t.empty() && !(time > t.back()))
      throw ConfigError(SourceLocation{path, lineNo, 0, "t"}, "time does not increase");
    t.push_back(time);
    qs.push_back(q);
    fs.push_back(f);
    es.push_back(e);
    lines.push_back(lineNo);
  }
  const int N = static_cast<int>(t.size());
  if (N < settings.window + 1)
    throw ConfigError(SourceLocation{path, 0, 0, ""}, "too few samples: " + std::to_string(N) +
                                                          " rows with measured tensions, fewer than the differentiation window (" +
                                                          std::to_string(settings.window) + ") and one");
  const double dt = (t.back() - t.front()) / (N - 1);
  for (int k = 1; k < N; ++k)
    if (std::abs(t[static_cast<size_t>(k)] - t[static_cast<size_t>(k - 1)] - dt) > 1e-3 * dt + 1e-9)
      throw ConfigError(SourceLocation{path, lines[static_cast<size_t>(k)], 0, "t"},
                        "the time step is not uniform (a gap in the log): the differentiation needs evenly spaced rows");
  // An averaging load cell (tension delay d rows > 0): the tensions of row k + d belong to the
  // state of row k, under a triangular window of half-width d dt (two cascaded moving averages of
  // d dt); the second difference (q[k+d] - 2 q[k] + q[k-d]) / (d dt)^2 is exactly the mean of qdd
  // under that window, so it is the acceleration paired with them, not the Savitzky-Golay one
  // (docs/calibration.md, "Where the bias came from"). Both are then smoothed by the same filter.
  const double shift = settings.tensionDelay / dt;
  const int d = static_cast<int>(std::lround(shift));
  if (!(settings.tensionDelay >= 0.0) || std::abs(shift - d) > 1e-3)
    throw ConfigError(SourceLocation{path, 0, 0, ""}, "the tension delay (" + std::to_string(settings.tensionDelay) +
                                                          " s) is not a whole number of the log's time steps (" +
                                                          std::to_string(dt) + " s)");
  const int first = d, rows = N - 2 * d;  // rows k = d .. N - d - 1 have both q[k +- d] and tm[k + d]
  if (rows < settings.window + 1)
    throw ConfigError(SourceLocation{path, 0, 0, ""}, "too few samples: " + std::to_string(N) +
                                                          " rows with measured tensions, with the tension delay of " +
                                                          std::to_string(d) + " rows fewer than the differentiation window (" +
                                                          std::to_string(settings.window) + ") and one");
  MatX Q(rows, model.n), A(rows, model.n), F(rows, model.m), E(rows, model.p);
  for (int r = 0; r < rows; ++r) {
    const size_t k = static_cast<size_t>(first + r);
    Q.row(r) = qs[k].transpose();
    F.row(r) = fs[k + static_cast<size_t>(d)].transpose();
    E.row(r) = es[k].transpose();
    if (d > 0) A.row(r) = (qs[k + static_cast<size_t>(d)] - 2.0 * qs[k] + qs[k - static_cast<size_t>(d)]).transpose() / (d * d * dt * dt);
  }
  MatX q, qd, qdd, f, fd, fdd, e, ed, edd;
  savitzkyGolay(Q, dt, settings.window, settings.order, q, qd, qdd);
  if (d > 0) {
    MatX ad, add;
    savitzkyGolay(A, dt, settings.window, settings.order, qdd, ad, add);
  }
  savitzkyGolay(F, dt, settings.window, settings.order, f, fd, fdd);
  if (model.p > 0) savitzkyGolay(E, dt, settings.window, settings.order, e, ed, edd);
  const int h = settings.window / 2, keep = rows - 2 * h;
  auto append = [&](MatX& dst, const MatX& src) {
    MatX m(dst.rows() + keep, src.cols());
    if (dst.rows()) m.topRows(dst.rows()) = dst;
    m.bottomRows(keep) = src.middleRows(h, keep);
    dst = m;
  };
  if (out.q.rows() == 0) {
    out.q.resize(0, model.n), out.qdot.resize(0, model.n), out.qdd.resize(0, model.n);
    out.tensions.resize(0, model.m), out.efforts.resize(0, model.p);
  }
  append(out.q, q);
  append(out.qdot, qd);
  append(out.qdd, qdd);
  append(out.tensions, f);
  if (model.p > 0) append(out.efforts, e);
  else out.efforts.resize(out.q.rows(), 0);
  for (int k = h; k < h + keep; ++k) out.sources.push_back(path + ":" + std::to_string(lines[static_cast<size_t>(first + k)]));
}

}  // namespace

IdentificationSamples readIdentificationLogs(const std::vector<std::string>& paths, const Model& model,
                                             const IdentificationSettings& settings, int maxSamples) {
  if (paths.empty()) throw ConfigError("identify: no log given");
  IdentificationSamples all;
  for (const auto& p : paths) readOne(p, model, settings, all);
  const Eigen::Index N = all.q.rows();
  if (maxSamples > 0 && N > maxSamples) {
    IdentificationSamples s;
    s.q.resize(maxSamples, model.n), s.qdot.resize(maxSamples, model.n), s.qdd.resize(maxSamples, model.n);
    s.tensions.resize(maxSamples, model.m), s.efforts.resize(maxSamples, model.p);
    for (int k = 0; k < maxSamples; ++k) {
      const Eigen::Index i = static_cast<Eigen::Index>(std::llround(static_cast<double>(k) * static_cast<double>(N - 1) / (maxSamples - 1)));
      s.q.row(k) = all.q.row(i), s.qdot.row(k) = all.qdot.row(i), s.qdd.row(k) = all.qdd.row(i);
      s.tensions.row(k) = all.tensions.row(i), s.efforts.row(k) = all.efforts.row(i);
      s.sources.push_back(all.sources[static_cast<size_t>(i)]);
    }
    return s;
  }
  return all;
}

nlohmann::json identificationJson(const Model& model, const IdentificationResult& r) {
  nlohmann::json j;
  j["model"] = model.name;
  j["samples"] = r.samples;
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["variance_factor"] = r.varianceFactor;
  j["regressor_condition"] = r.condition;
  j["structural_rank"] = r.structuralRank;
  j["constraint_distance"] = r.unconstrainedDistance;
  auto vec = [](const VecX& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  j["residual_rms_before"] = vec(r.rmsBefore);
  j["residual_rms_after"] = vec(r.rmsAfter);
  j["joint_sigma"] = vec(r.jointSigma);
  nlohmann::json ps = nlohmann::json::array();
  for (const auto& p : r.parameters)
    ps.push_back({{"name", p.name}, {"prior", p.prior}, {"estimate", p.estimate}, {"change", p.estimate - p.prior},
                  {"sigma", p.sigma}, {"identifiable", p.identifiable}});
  j["parameters"] = ps;
  const auto names = inertialParameterNames(model);
  auto combos = [&](const std::vector<BaseParameter>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& b : list) {
      nlohmann::json terms = nlohmann::json::object();
      for (Eigen::Index i = 0; i < b.vector.size(); ++i)
        if (std::abs(b.vector[i]) > 0.05) terms[names[static_cast<size_t>(i)] + "/" + std::to_string(r.scale[i])] = b.vector[i];
      a.push_back({{"singular_value", b.singularValue}, {"prior", b.prior}, {"estimate", b.estimate}, {"sigma", b.sigma},
                   {"terms", terms}});
    }
    return a;
  };
  j["base_parameters"] = combos(r.base);
  j["held"] = combos(r.held);
  return j;
}

}  // namespace trispace
