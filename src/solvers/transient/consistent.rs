//! Consistent initial conditions: velocities projected onto the velocity constraints,
//! accelerations and multipliers solved for, with the time and velocity derivatives of
//! the constraints by central differences.

use super::GeneralizedAlpha;
use crate::assembly::assemble;
use crate::error::SolveError;
use crate::model::retract::retract;
use crate::model::{Coefficients, State};

impl GeneralizedAlpha<'_> {
    /// Make `state` consistent at its time: project velocities onto the velocity
    /// constraints, then solve for accelerations and multipliers
    /// (`M vdot + B^T lambda = F`, `B vdot = -(d/dt)^2 phi` along the motion).
    pub fn initialize(&mut self, state: &mut State) -> Result<(), SolveError> {
        let model = self.model;
        let (n_dof, n_mult) = (model.n_dof(), model.n_multipliers());
        state.vdot.fill(0.0);
        state.lambda.fill(0.0);
        let coeffs = Coefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 0.0,
            multiplier: 1.0,
            constraint: 1.0,
        };
        self.factor(state, coeffs, 0)?;
        if n_mult > 0 {
            // velocity projection: [M B^T; B 0][dv; mu] = [0; -(B v + phi_t)]
            let eps_t = 1e-6 * self.h.max(1e-9);
            let phi_t = self.phi_time_derivative(state, eps_t)?;
            let mut x = vec![0.0; n_dof + n_mult];
            x[..n_dof].copy_from_slice(&state.v);
            let mut bv = vec![0.0; n_dof + n_mult];
            self.model.pattern().mul_add(&self.values, &x, &mut bv);
            let mut rhs = vec![0.0; n_dof + n_mult];
            for m in 0..n_mult {
                rhs[n_dof + m] = -(bv[n_dof + m] + phi_t[m]);
            }
            if rhs.iter().any(|v| v.abs() > 0.0) {
                self.lu
                    .solve_in_place(&mut rhs)
                    .map_err(|f| self.singular(state.t, 0, f))?;
                for i in 0..n_dof {
                    state.v[i] += rhs[i];
                }
            }
        }
        // accelerations
        let bias = if n_mult > 0 {
            self.acceleration_bias(state)?
        } else {
            Vec::new()
        };
        let bad = assemble(
            model,
            &self.params,
            state,
            &mut self.ws,
            &mut self.forces,
            &mut self.phi,
            None,
        );
        if let Some(e) = bad {
            return Err(self.not_finite(state.t, 0, e));
        }
        let mut rhs = vec![0.0; n_dof + n_mult];
        rhs[..n_dof].copy_from_slice(&self.forces);
        for m in 0..n_mult {
            rhs[n_dof + m] = -bias[m];
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|f| self.singular(state.t, 0, f))?;
        state.vdot.copy_from_slice(&rhs[..n_dof]);
        state.a.copy_from_slice(&rhs[..n_dof]);
        state.lambda.copy_from_slice(&rhs[n_dof..]);
        self.factor_h = f64::NAN;
        Ok(())
    }

    /// `phi` at `state` with time `t` and configuration `exp(eps v) q`.
    fn phi_along(
        &mut self,
        state: &State,
        eps: f64,
        t: f64,
        out: &mut [f64],
    ) -> Result<(), SolveError> {
        let mut s = state.clone();
        let step: Vec<f64> = state.v.iter().map(|v| v * eps).collect();
        retract(self.model, state, &step, &mut s);
        s.t = t;
        let bad = assemble(
            self.model,
            &self.params,
            &s,
            &mut self.ws,
            &mut self.forces,
            out,
            None,
        );
        match bad {
            Some(e) => Err(self.not_finite(t, 0, e)),
            None => Ok(()),
        }
    }

    fn phi_time_derivative(&mut self, state: &State, eps: f64) -> Result<Vec<f64>, SolveError> {
        let n = self.model.n_multipliers();
        let (mut p, mut m) = (vec![0.0; n], vec![0.0; n]);
        self.phi_along(state, 0.0, state.t + eps, &mut p)?;
        self.phi_along(state, 0.0, state.t - eps, &mut m)?;
        Ok(p.iter()
            .zip(&m)
            .map(|(a, b)| (a - b) / (2.0 * eps))
            .collect())
    }

    /// `d^2/ds^2 phi(exp(s v) q, t + s)` at `s = 0` by central differences: the part of the
    /// acceleration-level constraint that does not multiply `vdot`.
    fn acceleration_bias(&mut self, state: &State) -> Result<Vec<f64>, SolveError> {
        let n = self.model.n_multipliers();
        let vmax = state.v.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1.0);
        // step small against every motion yet far above round-off: 1e-4 rad or m of motion
        let eps = 1e-4 / vmax;
        let (mut p, mut z, mut m) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.phi_along(state, eps, state.t + eps, &mut p)?;
        self.phi_along(state, 0.0, state.t, &mut z)?;
        self.phi_along(state, -eps, state.t - eps, &mut m)?;
        Ok((0..n)
            .map(|i| (p[i] - 2.0 * z[i] + m[i]) / (eps * eps))
            .collect())
    }
}
