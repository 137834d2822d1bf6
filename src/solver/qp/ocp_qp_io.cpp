#include "solver/qp/ocp_qp_io.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

namespace codrive::solver {

namespace {
void put(std::ofstream& o, const Eigen::MatrixXd& m) {
  o << m.rows() << ' ' << m.cols();
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) o << ' ' << m(i, j);
  o << '\n';
}
// One number; strtod because operator>> rejects the "inf" / "-inf" the writer emits for
// inactive bounds.
double number(std::ifstream& in) {
  std::string token;
  if (!(in >> token)) throw std::runtime_error("OCP-QP dump: truncated");
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size()) throw std::runtime_error("OCP-QP dump: bad number " + token);
  return value;
}
void get(std::ifstream& in, Eigen::MatrixXd& m) {
  int r = 0, c = 0;
  if (!(in >> r >> c) || r != m.rows() || c != m.cols()) throw std::runtime_error("OCP-QP dump: size mismatch");
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = number(in);
}
void get(std::ifstream& in, Eigen::VectorXd& v) {
  Eigen::MatrixXd m(v.size(), 1);
  get(in, m);
  v = m.col(0);
}
template <class F>
void eachBlock(OcpQp& qp, F&& f) {
  const int N = qp.dims.N;
  for (int k = 0; k <= N; ++k) {
    if (k < N) f(qp.A[k]), f(qp.B[k]), f(qp.b[k]);
    f(qp.Q[k]), f(qp.R[k]), f(qp.S[k]), f(qp.q[k]), f(qp.r[k]);
    f(qp.lbx[k]), f(qp.ubx[k]), f(qp.lbu[k]), f(qp.ubu[k]);
    f(qp.C[k]), f(qp.D[k]), f(qp.lg[k]), f(qp.ug[k]);
    for (SoftPenalty* sp : {&qp.soft_x[k], &qp.soft_u[k], &qp.soft_g[k]})
      f(sp->lin_lower), f(sp->lin_upper), f(sp->quad_lower), f(sp->quad_upper);
  }
  f(qp.x0);
}
}  // namespace

void writeOcpQp(const OcpQp& qp_in, const std::string& path) {
  std::ofstream o(path);
  o.precision(std::numeric_limits<double>::max_digits10);
  const OcpQpDims& d = qp_in.dims;
  o << d.N << ' ' << (d.fixed_initial_state ? 1 : 0) << '\n';
  for (int k = 0; k <= d.N; ++k) o << d.nx[k] << ' ' << d.nu[k] << ' ' << d.ng[k] << '\n';
  OcpQp& qp = const_cast<OcpQp&>(qp_in);  // eachBlock only reads here
  eachBlock(qp, [&](auto& m) { put(o, m); });
}

OcpQp readOcpQp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  OcpQpDims d;
  int fixed = 1;
  in >> d.N >> fixed;
  d.fixed_initial_state = fixed != 0;
  d.nx.resize(d.N + 1), d.nu.resize(d.N + 1), d.ng.resize(d.N + 1);
  for (int k = 0; k <= d.N; ++k) in >> d.nx[k] >> d.nu[k] >> d.ng[k];
  if (!in) throw std::runtime_error("OCP-QP dump: bad header");
  OcpQp qp(d);
  eachBlock(qp, [&](auto& m) { get(in, m); });
  return qp;
}

}  // namespace codrive::solver
