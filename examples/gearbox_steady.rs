use driveline::model::State;
use driveline::reference::ReferenceGearbox;
use driveline::solvers::steady::SteadyOptions;
fn main() {
    for g in [ReferenceGearbox::hard(), ReferenceGearbox::resilient()] {
        let t0 = std::time::Instant::now();
        let m = match g.build() {
            Ok(m) => m,
            Err(e) => {
                println!("build error: {e}");
                continue;
            }
        };
        let t1 = std::time::Instant::now();
        let mut s = State::initial(&m);
        let r = SteadyOptions::default().solve(&m, &m.params(), &mut s);
        let t2 = std::time::Instant::now();
        println!(
            "{:?}: build {:?} steady {:?} -> {:?}",
            g.mounting,
            t1 - t0,
            t2 - t1,
            r
        );
        println!("dof {} mult {}", m.n_dof(), m.n_multipliers());
        let o = |e: &str, q: &str| m.element_output(&m.params(), e, q, &s).unwrap_or(f64::NAN);
        println!(
            "2RG speed {:.6}",
            s.node_velocity(&m, m.node_id("2RG").unwrap())[3]
        );
        for mesh in [
            "M1_UR", "M1_LR", "M1_UL", "M1_LL", "M2_UR", "M2_LR", "M2_UL", "M2_LL",
        ] {
            println!(
                "{mesh}: TE {:.4e} moment {:.1}",
                o(mesh, "transmission_error_rad"),
                o(mesh, "moment_nm")
            );
        }
        println!(
            "Q_UR twist {:.5} torque {:.1}",
            o("Q_UR", "twist_rad"),
            o("Q_UR", "torque_nm")
        );
        for bb in ["gB1", "GB1", "GB2"] {
            println!(
                "{bb}: {:.1} N (z {:.1})",
                o(bb, "force_magnitude_n"),
                o(bb, "force_z_n")
            );
        }
        println!(
            "TB z {:.1} N  x {:.1}",
            o("TB", "force_z_n"),
            o("TB", "force_x_n")
        );
        println!(
            "CJ_R defl {:.4e} {:.4e} {:.4e} {:.4e} {:.4e}",
            o("CJ_R", "deflection_dx_m"),
            o("CJ_R", "deflection_dy_m"),
            o("CJ_R", "deflection_dz_m"),
            o("CJ_R", "deflection_theta_y_rad"),
            o("CJ_R", "deflection_theta_z_rad")
        );
        let c = &s.rigid[m.nodes()[m.node_id("case").unwrap().index()].config_offset];
        println!(
            "case disp {:?} rot {:?}",
            c.position - nalgebra::Vector3::new(1.0, 0.0, 0.0),
            c.orientation.scaled_axis()
        );
    }
}
