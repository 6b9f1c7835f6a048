#include "solver/quasi_steady.hpp"

#include <cmath>
#include <stdexcept>

#include "solver/calm_water.hpp"
#include "solver/equilibrium.hpp"

namespace broach {

const QuasiSteadyEquilibrium* QuasiSteadyHeading::stable() const {
  for (const auto& e : equilibria)
    if (e.stable) return &e;
  return nullptr;
}

QuasiSteadyResult quasi_steady(const BuiltCraft& b, const QuasiSteadyRequest& req) {
  const Craft& craft = b.craft;
  const double delta_max_rad = std::isnan(req.delta_max_rad) ? craft.autopilot.max_deflection_rad : req.delta_max_rad;
  int jet = -1;
  for (std::size_t i = 0; i < craft.forces.size(); ++i)
    if (craft.forces[i]->name() == "waterjet") jet = static_cast<int>(i);
  if (jet < 0) throw std::runtime_error("quasi-steady: the craft has no water-jet model");
  const CalmWaterState calm =
      calm_water_equilibrium(craft, req.Fr, -b.geometry.zG_above_water_m, b.geometry.rest.pose.trim_rad);
  QuasiSteadyResult out;
  out.Fr = req.Fr;
  out.calm_speed_mps = calm.speed_mps;
  out.jet_setting = calm.jet_setting;
  out.delta_max_rad = delta_max_rad;
  RegularWave wave;
  wave.length_m = req.lambda_over_L * craft.Lpp_m;
  wave.height_m = req.H_over_lambda * wave.length_m;
  wave.g_m_s2 = craft.g_m_s2;
  wave.rho_kg_m3 = craft.rho_kg_m3;
  out.wave_length_m = wave.length_m;
  out.wave_height_m = wave.height_m;
  out.celerity_mps = wave.celerity();
  const int N = std::max(4, req.points);

  // Everything but the jet, gravity included (body frame).
  auto off_jet = [&](const EquilibriumSolution& s) {
    Wrench w = s.wrench;
    w.force_b -= s.per_model[jet].force_b;
    w.moment_b -= s.per_model[jet].moment_b;
    return w;
  };

  for (double chi : req.headings_rad) {
    if (!(std::abs(chi) < 0.5 * 3.141592653589793))
      throw std::invalid_argument("quasi-steady: |heading| must be below 90 deg");
    QuasiSteadyHeading h;
    h.heading_rad = chi;
    h.speed_mps = out.celerity_mps / std::cos(chi);
    EquilibriumProblem p;
    p.state.position_e = Eigen::Vector3d(0, 0, calm.z_G_e_m);
    p.state.euler_rad = Eigen::Vector3d(0, calm.trim_rad, chi);
    const Eigen::Vector3d v_e(out.celerity_mps, out.celerity_mps * std::tan(chi), 0);
    p.state.velocity_b = rotation_eb(p.state.euler_rad).transpose() * v_e;
    p.reference_speed_mps = h.speed_mps;
    p.free = {EquilibriumDof::heave, EquilibriumDof::pitch, EquilibriumDof::roll};
    p.tolerance = 1e-9;
    // Calm water at U, jet off: the reference force and moment.
    EquilibriumProblem pc = p;
    pc.controls.jet_setting = 0;
    const EquilibriumSolution sc = solve_equilibrium(craft, pc);
    const Wrench calm_off = off_jet(sc);
    h.resistance_N = -calm_off.force_b.x();
    {
      // Thrust at U and the calm-water setting, delta = 0, at the calm attitude at U.
      EquilibriumProblem pt = pc;
      pt.state = sc.state;
      pt.controls.jet_setting = calm.jet_setting;
      pt.free = {};
      const EquilibriumSolution st = solve_equilibrium(craft, pt);
      h.thrust_N = st.per_model[jet].force_b.x();
    }
    const double dX = h.thrust_N - h.resistance_N;
    MotionState guess_off = sc.state, guess_on = sc.state;
    for (int i = 0; i < N; ++i) {
      QuasiSteadyPoint q;
      q.xi_over_lambda = static_cast<double>(i) / N;
      EquilibriumProblem pw = p;
      pw.wave = &wave;
      pw.t_s = 0;
      pw.state = guess_off;
      pw.state.position_e.x() = q.xi_over_lambda * wave.length_m;
      pw.controls.jet_setting = 0;
      EquilibriumSolution so = solve_equilibrium(craft, pw);
      if (!so.converged) {  // retry from the calm attitude
        pw.state = sc.state;
        pw.state.position_e.x() = q.xi_over_lambda * wave.length_m;
        so = solve_equilibrium(craft, pw);
      }
      const Wrench off = off_jet(so);
      q.X_wave_N = off.force_b.x() - calm_off.force_b.x();
      q.N_wave_Nm = off.moment_b.z() - calm_off.moment_b.z();
      q.minus_dX_N = -dX;
      q.z_G_e_m = so.state.position_e.z();
      q.pitch_rad = so.state.euler_rad.y();
      q.roll_rad = so.state.euler_rad.x();
      // Jet on at the calm setting, nozzle hard over against the wave moment.
      EquilibriumProblem pj = pw;
      pj.state = guess_on;
      pj.state.position_e.x() = q.xi_over_lambda * wave.length_m;
      pj.controls.jet_setting = calm.jet_setting;
      pj.controls.nozzle_rad = (q.N_wave_Nm >= 0 ? 1.0 : -1.0) * delta_max_rad;
      EquilibriumSolution sj = solve_equilibrium(craft, pj);
      if (!sj.converged) {
        pj.state = so.state;
        sj = solve_equilibrium(craft, pj);
      }
      const double N_steer = sj.per_model[jet].moment_b.z();
      q.minus_N_steer_Nm = -N_steer;
      q.converged = so.converged && sj.converged;
      if (so.converged) guess_off = so.state;
      if (sj.converged) guess_on = sj.state;
      h.points.push_back(q);
    }
    // Crossings of X_wave = -Delta X on the periodic grid.
    for (int i = 0; i < N; ++i) {
      const QuasiSteadyPoint& a = h.points[i];
      const QuasiSteadyPoint& c = h.points[(i + 1) % N];
      const double ga = a.X_wave_N + dX, gc = c.X_wave_N + dX;
      if ((ga > 0) == (gc > 0) || ga == gc) continue;
      const double t = ga / (ga - gc);
      QuasiSteadyEquilibrium e;
      double x = a.xi_over_lambda + t / N;
      e.xi_over_lambda = x - std::floor(x);
      e.stable = ga > 0 && gc <= 0;
      e.N_wave_Nm = a.N_wave_Nm + t * (c.N_wave_Nm - a.N_wave_Nm);
      e.N_steer_Nm = std::abs(a.minus_N_steer_Nm) + t * (std::abs(c.minus_N_steer_Nm) - std::abs(a.minus_N_steer_Nm));
      e.steering_holds = e.N_steer_Nm >= std::abs(e.N_wave_Nm);
      h.equilibria.push_back(e);
    }
    out.headings.push_back(std::move(h));
  }
  return out;
}

}  // namespace broach
