#include "rossini_core/linear_program.h"

#include <glpk.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace rossini_core {
namespace {

int boundType(double lb, double ub) {
  const bool has_lb = std::isfinite(lb), has_ub = std::isfinite(ub);
  if (has_lb && has_ub) return lb == ub ? GLP_FX : GLP_DB;
  if (has_lb) return GLP_LO;
  if (has_ub) return GLP_UP;
  return GLP_FR;
}

void checkBounds(double lb, double ub, const std::string& what) {
  if (std::isnan(lb) || std::isnan(ub)) throw std::invalid_argument(what + ": NaN bound");
  if (lb > ub)
    throw std::invalid_argument(what + ": lower bound " + std::to_string(lb) + " > upper bound " + std::to_string(ub));
}

struct ProblemDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

}  // namespace

const char* toString(LinearProgram::Status status) {
  switch (status) {
    case LinearProgram::Status::Optimal: return "optimal";
    case LinearProgram::Status::Feasible: return "feasible";
    case LinearProgram::Status::Infeasible: return "infeasible";
    case LinearProgram::Status::Unbounded: return "unbounded";
    case LinearProgram::Status::NoSolution: return "no_solution";
  }
  return "unknown";
}

std::size_t LinearProgram::addVariable(double lb, double ub, double cost, bool integer, std::string name) {
  checkBounds(lb, ub, "variable '" + name + "'");
  if (!std::isfinite(cost)) throw std::invalid_argument("variable '" + name + "': non-finite cost");
  columns_.push_back({lb, ub, cost, integer, std::move(name)});
  return columns_.size() - 1;
}

std::size_t LinearProgram::addConstraint(const std::vector<std::pair<std::size_t, double>>& terms, double lb, double ub,
                                         std::string name) {
  checkBounds(lb, ub, "constraint '" + name + "'");
  for (const auto& [col, coef] : terms) {
    if (col >= columns_.size()) throw std::invalid_argument("constraint '" + name + "': unknown variable index");
    if (!std::isfinite(coef)) throw std::invalid_argument("constraint '" + name + "': non-finite coefficient");
  }
  rows_.push_back({terms, lb, ub, std::move(name)});
  return rows_.size() - 1;
}

LinearProgram::Result LinearProgram::solve(double time_limit_seconds) const {
  glp_term_out(GLP_OFF);
  std::unique_ptr<glp_prob, ProblemDeleter> lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), sense_ == Sense::Minimize ? GLP_MIN : GLP_MAX);
  bool mip = false;
  if (!columns_.empty()) glp_add_cols(lp.get(), static_cast<int>(columns_.size()));
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    const Column& c = columns_[j];
    const int col = static_cast<int>(j) + 1;
    glp_set_col_bnds(lp.get(), col, boundType(c.lb, c.ub), std::isfinite(c.lb) ? c.lb : 0.0,
                     std::isfinite(c.ub) ? c.ub : 0.0);
    glp_set_obj_coef(lp.get(), col, c.cost);
    if (c.integer) {
      glp_set_col_kind(lp.get(), col, GLP_IV);
      mip = true;
    }
  }
  if (!rows_.empty()) glp_add_rows(lp.get(), static_cast<int>(rows_.size()));
  std::vector<int> ind;
  std::vector<double> val;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const Row& r = rows_[i];
    const int row = static_cast<int>(i) + 1;
    glp_set_row_bnds(lp.get(), row, boundType(r.lb, r.ub), std::isfinite(r.lb) ? r.lb : 0.0,
                     std::isfinite(r.ub) ? r.ub : 0.0);
    ind.assign(1, 0);
    val.assign(1, 0.0);
    for (const auto& [col, coef] : r.terms) {
      ind.push_back(static_cast<int>(col) + 1);
      val.push_back(coef);
    }
    glp_set_mat_row(lp.get(), row, static_cast<int>(r.terms.size()), ind.data(), val.data());
  }

  const int time_limit_ms =
      time_limit_seconds > 0.0 ? static_cast<int>(std::min(time_limit_seconds * 1000.0, 2.0e9)) : INT32_MAX;
  Result result;
  const auto t0 = std::chrono::steady_clock::now();
  if (!mip) {
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_ON;
    parm.tm_lim = time_limit_ms;
    int ret = glp_simplex(lp.get(), &parm);
    if (exact_ && ret == 0) {
      parm.presolve = GLP_OFF;
      ret = glp_exact(lp.get(), &parm);
    }
    const int st = glp_get_status(lp.get());
    if (ret == GLP_ENOPFS || st == GLP_NOFEAS) {
      result.status = Status::Infeasible;
    } else if (ret == GLP_ENODFS || st == GLP_UNBND) {
      result.status = Status::Unbounded;
    } else if (ret == 0 && st == GLP_OPT) {
      result.status = Status::Optimal;
    } else {
      result.status = Status::NoSolution;
      result.message = "glp_simplex returned " + std::to_string(ret) + ", status " + std::to_string(st);
    }
    if (result.status == Status::Optimal) {
      result.objective = glp_get_obj_val(lp.get());
      for (std::size_t j = 0; j < columns_.size(); ++j)
        result.x.push_back(glp_get_col_prim(lp.get(), static_cast<int>(j) + 1));
    }
  } else {
    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_ON;
    parm.br_tech = GLP_BR_PCH;  // hybrid pseudo-cost branching
    parm.bt_tech = GLP_BT_BLB;  // best local bound backtracking
    parm.mir_cuts = GLP_ON;     // mixed-integer rounding cuts: measured best on the assignment MILP
    parm.fp_heur = GLP_ON;
    parm.tm_lim = time_limit_ms;
    const int ret = glp_intopt(lp.get(), &parm);
    const int st = glp_mip_status(lp.get());
    if (ret == GLP_ENOPFS || st == GLP_NOFEAS) {
      result.status = Status::Infeasible;
    } else if (ret == GLP_ENODFS) {
      result.status = Status::Unbounded;
      result.message = "the LP relaxation has no dual feasible solution";
    } else if (st == GLP_OPT) {
      result.status = Status::Optimal;
    } else if (st == GLP_FEAS) {
      result.status = Status::Feasible;
      result.message = ret == GLP_ETMLIM ? "time limit reached; best incumbent returned" : "search stopped early";
    } else {
      result.status = Status::NoSolution;
      result.message = ret == GLP_ETMLIM ? "time limit reached before any feasible solution"
                                         : "glp_intopt returned " + std::to_string(ret);
    }
    if (result.status == Status::Optimal || result.status == Status::Feasible) {
      result.objective = glp_mip_obj_val(lp.get());
      for (std::size_t j = 0; j < columns_.size(); ++j)
        result.x.push_back(glp_mip_col_val(lp.get(), static_cast<int>(j) + 1));
    }
  }
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace rossini_core
