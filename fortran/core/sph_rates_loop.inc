! One instantiation of the fused rate loop: continuity, momentum and, when compiled
! in, artificial viscosity, laminar viscosity and density diffusion. Set before including:
!   RATES_NAME, KERNEL_GRADIENT_SHAPE, KERNEL_SIGMA, SUPPORT_FACTOR, WITH_AV (0/1),
!   WITH_VISCOSITY (0 off, 1 Monaghan-Cleary, 2 Morris),
!   DIFFUSION_FORM (0 off, 1 Molteni-Colagrossi, 2 Antuono), ENERGY (0/1).
! The laminar viscous term is that of Monaghan & Cleary (Monaghan 2005, eq. 6.4) with
! mu = rho nu, in the form Colagrossi et al. (2011, PRE 84:026705) show consistent at a
! free surface:
!   a_i += 2 (d + 2) nu / rho_i sum_j (rho_i + rho_j) / 2 pi_ij V_j grad_i W_ij,
!   pi_ij = (u_j - u_i) . (x_j - x_i) / r_ij^2, d = 2,
! the artificial viscosity's pair force with a physical coefficient. Each pair
! dissipates along its line, 2 mu e:e in the continuum; the Laplacian form of Morris et
! al. (1997), sum (u_j - u_i) F, dissipates mu |grad u|^2, the same in the bulk but half
! the damping of a standing wave, whose dissipation the free surface's stress condition
! sets (measured: 0.50 nu at H/dx = 20 and 40, benchmarks/standing_wave_viscosity.py).
! The Morris form (scheme.viscous_form = "morris"),
!   a_i += nu / rho_i sum_j (rho_i + rho_j) V_j F(r_ij) (u_i - u_j),  grad_i W_ij = F x_ij,
! is exact for a shear flow on a square lattice, where the Monaghan-Cleary sum weighs
! the pairs at 45 degrees that such a lattice lacks (its shear viscosity there is 11 %
! low at h/dx = 1.5, 4 % at 2, 1.7 % at 2.5; tests/test_poiseuille.py). Morris writes
! r^2 + eta^2, eta^2 = 0.01 h^2, against r -> 0; but x_ij . grad W / r^2 = F(r) is finite
! at r = 0 for all three kernels, and that eta lowers the lattice's Laplacian by 1.5 %
! at every resolution, so it is left out.
! Boundary particles enter with u_viscous (their free-slip mirror or their no-slip
! velocity 2 u_w - u_extrapolated, see the boundary pass).
! Terms compiled out cost nothing: no flag is tested inside the loop. With ENERGY 1
! (the energy budget: an extra argument) the loop also sums what each stabilising term
! takes out of the fluid's energy, and the work of the wall condition:
!   viscous:   - sum over pairs of the viscous pair force (artificial and laminar)
!              times the pair's relative velocity (fluid pairs once, fluid-boundary
!              pairs with the wall's own velocity), so that the power of the
!              boundary's viscous force is left to the work of the boundary;
!   diffusive: - sum_i V_i p_i / rho_i D_i, the elastic energy the diffusion removes;
!   wall:      sum over fluid-boundary pairs of V_i V_w p_w (u_w - u_i) . grad_i W_iw, the
!              power of the boundary particles' pressure on the fluid's motion relative
!              to them, beyond the power of the body (which counts only u_w): a physical
!              wall does no such work, so this is the wall condition's own error.
! The tensile-instability control (scheme%tensile_control, Sun et al. 2018) takes
! p_j - p_i for a particle in tension inside the fluid (state%bulk, set each step); its
! pairs are then not equal and opposite, and the energy budget does not close there.

#if ENERGY
    subroutine RATES_NAME(state, cells, scheme, max_acceleration, dissipation)
#else
    subroutine RATES_NAME(state, cells, scheme, max_acceleration)
#endif
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(out) :: max_acceleration
#if ENERGY
        ! viscous, diffusive dissipation and wall work [W per unit width]
        real(wp), intent(out) :: dissipation(3)
#else
        real(wp) :: dissipation(3)
#endif

        ! the fields go in as explicit-shape arrays: read through the derived type, the
        ! pair loop reloaded every array descriptor per pair (registers run short)
        call pair_loop(state%n, state%n_fluid, state%fluid_index, state%x, state%y, &
                       state%u, state%v, state%rho, state%p, state%volume, &
                       state%u_viscous, state%v_viscous, state%u_slip, state%v_slip, &
                       state%fluid_weight, state%bulk, &
                       state%grad_rho_x, state%grad_rho_y, state%du, state%dv, state%drho, &
                       max_acceleration, dissipation)

    contains

        subroutine pair_loop(n, n_fluid, fluid_index, x, y, u, v, rho, p, volume, &
                             u_viscous, v_viscous, u_slip, v_slip, fluid_weight, bulk, &
                             grad_rho_x, grad_rho_y, du, dv, drho, max_acceleration, &
                             dissipation)
            integer, intent(in) :: n, n_fluid, fluid_index(n_fluid)
            real(wp), intent(in) :: x(n), y(n), u(n), v(n), rho(n), p(n), volume(n)
            real(wp), intent(in) :: u_viscous(n), v_viscous(n), u_slip(n), v_slip(n)
            real(wp), intent(in) :: fluid_weight(n)
            integer, intent(in) :: bulk(n)
            real(wp), intent(in) :: grad_rho_x(n), grad_rho_y(n)
            real(wp), intent(inout) :: du(n), dv(n), drho(n)
            real(wp), intent(out) :: max_acceleration, dissipation(3)
            real(wp) :: viscous_rate, diffusive_rate, wall_rate
            integer :: k, i, j, s, n_segments, segments_cell
            integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
            real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
            real(wp) :: h, h_inv, gradient_norm, support2, xi, yi, ui, vi, rhoi, p_i, sx, sy
            ! p_i as the pressure gradient pairs it: -p_i under the tensile control
            real(wp) :: p_own
            logical :: tensile_control
            real(wp) :: dx, dy, r2, f, gx, gy, du_ij, dv_ij, p_ij, div_ij
            real(wp) :: sum_div, sum_px, sum_py, acc_x, acc_y
            real(wp) :: av_coeff, diff_coeff
#if WITH_AV || WITH_VISCOSITY
            real(wp) :: u_i_viscous, v_i_viscous
#endif
#if WITH_AV
            real(wp) :: sum_avx, sum_avy, pair_viscosity
#endif
#if WITH_VISCOSITY
            real(wp) :: laminar_coeff, sum_lvx, sum_lvy, pair_laminar, du_viscous, dv_viscous
#endif
#if WITH_VISCOSITY && ENERGY
            real(wp) :: sum_lv_power
#endif
#if WITH_AV && ENERGY
            real(wp) :: sum_av_power
#endif
#if ENERGY
            real(wp) :: sum_wall_power
#endif
#if DIFFUSION_FORM > 0
            real(wp) :: sum_diffusion, pair_diffusion
#endif
#if DIFFUSION_FORM == 2
            real(wp) :: grad_x_i, grad_y_i
#endif

            h = scheme%h
            h_inv = 1.0_wp / h
            gradient_norm = KERNEL_SIGMA * h_inv**4
            support2 = (SUPPORT_FACTOR * h)**2
            av_coeff = scheme%alpha * h * scheme%c0 * scheme%rho0
            diff_coeff = scheme%delta * h * scheme%c0
#if WITH_VISCOSITY == 1
            ! 2 (d + 2) nu: the Monaghan-Cleary sum is a Laplacian over 2 (d + 2)
            laminar_coeff = 8.0_wp * scheme%viscosity
#elif WITH_VISCOSITY == 2
            laminar_coeff = scheme%viscosity
#endif
            tensile_control = scheme%tensile_control /= TENSILE_CONTROL_OFF
            max_acceleration = 0.0_wp
            viscous_rate = 0.0_wp
            diffusive_rate = 0.0_wp
            wall_rate = 0.0_wp

            segments_cell = 0
            !$omp parallel do default(none) schedule(dynamic, 64) &
            !$omp shared(n_fluid, fluid_index, x, y, u, v, rho, p, volume, u_viscous, u_slip) &
            !$omp shared(v_viscous, v_slip, fluid_weight, grad_rho_x, grad_rho_y, du, dv, drho) &
            !$omp shared(cells, scheme, h_inv, gradient_norm, support2, av_coeff, diff_coeff) &
            !$omp shared(bulk, tensile_control) private(p_own) &
            !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y) &
            !$omp firstprivate(segments_cell) &
            !$omp private(xi, yi, ui, vi, rhoi, p_i, sx, sy, dx, dy, r2, f, gx, gy) &
            !$omp private(du_ij, dv_ij, p_ij, div_ij, sum_div, sum_px, sum_py, acc_x, acc_y) &
#if WITH_AV || WITH_VISCOSITY
            !$omp private(u_i_viscous, v_i_viscous) &
#endif
#if WITH_AV
            !$omp private(sum_avx, sum_avy, pair_viscosity) &
#endif
#if WITH_VISCOSITY
            !$omp shared(laminar_coeff) &
            !$omp private(sum_lvx, sum_lvy, pair_laminar, du_viscous, dv_viscous) &
#endif
#if WITH_VISCOSITY && ENERGY
            !$omp private(sum_lv_power) &
#endif
#if WITH_AV && ENERGY
            !$omp private(sum_av_power) &
#endif
#if DIFFUSION_FORM > 0
            !$omp private(sum_diffusion, pair_diffusion) &
#endif
#if DIFFUSION_FORM == 2
            !$omp private(grad_x_i, grad_y_i) &
#endif
#if ENERGY
            !$omp reduction(+: viscous_rate, diffusive_rate, wall_rate) private(sum_wall_power) &
#endif
            !$omp reduction(max: max_acceleration)
            do k = 1, n_fluid
                i = fluid_index(k)
                xi = x(i)
                yi = y(i)
                ui = u(i)
                vi = v(i)
                rhoi = rho(i)
                p_i = p(i)
                ! Sun et al. (2018): under tension inside the fluid, p_j - p_i with every
                ! neighbour, which does not pull particles into pairs; at the free
                ! surface the missing neighbours would make it a force. The walls'
                ! dummy particles take part too: kept at p_w + p_i, their pull on fluid
                ! in tension is no longer balanced by the fluid's (measured: the 2D+t
                ! plane's fluid was drawn through its walls)
                p_own = p_i
                if (tensile_control) then
                    if (p_i < 0.0_wp .and. bulk(i) /= 0) p_own = -p_i
                end if
                sum_div = 0.0_wp
                sum_px = 0.0_wp
                sum_py = 0.0_wp
#if WITH_AV || WITH_VISCOSITY
                u_i_viscous = u_viscous(i)
                v_i_viscous = v_viscous(i)
#endif
#if WITH_AV
                sum_avx = 0.0_wp
                sum_avy = 0.0_wp
#endif
#if WITH_VISCOSITY
                sum_lvx = 0.0_wp
                sum_lvy = 0.0_wp
#endif
#if WITH_VISCOSITY && ENERGY
                sum_lv_power = 0.0_wp
#endif
#if DIFFUSION_FORM > 0
                sum_diffusion = 0.0_wp
#endif
#if WITH_AV && ENERGY
                sum_av_power = 0.0_wp
#endif
#if ENERGY
                sum_wall_power = 0.0_wp
#endif
#if DIFFUSION_FORM == 2
                grad_x_i = grad_rho_x(i)
                grad_y_i = grad_rho_y(i)
#endif
                ! over the explicit-shape arrays; dx, dy: x_i - x_j
#define STENCIL_X x
#define STENCIL_Y y
#define STENCIL_XI xi
#define STENCIL_YI yi
#define STENCIL_CACHED
#include "sph_stencil_pairs.inc"
                        if (j == i) cycle
                        f = gradient_norm * KERNEL_GRADIENT_SHAPE(sqrt(r2) * h_inv) * volume(j)
                        gx = f * dx                   ! V_j grad_i W_ij
                        gy = f * dy
                        du_ij = u(j) - ui
                        dv_ij = v(j) - vi
                        div_ij = du_ij * gx + dv_ij * gy
                        sum_div = sum_div + div_ij
                        p_ij = p(j) + p_own
                        sum_px = sum_px + p_ij * gx
                        sum_py = sum_py + p_ij * gy
#if ENERGY
                        sum_wall_power = sum_wall_power + (1.0_wp - fluid_weight(j)) * p(j) * div_ij
#endif
#if WITH_AV
                        ! pi_ij = (u_j - u_i).(x_j - x_i) / r^2; boundary particles enter with
                        ! their free-slip mirror velocity, whatever the walls (see the
                        ! boundary pass). Particles merged by the tensile instability (r = 0)
                        ! give 0, not 0 / 0
                        pair_viscosity = -((u_slip(j) - u_i_viscous) * dx &
                                           + (v_slip(j) - v_i_viscous) * dy) / max(r2, tiny(r2))
                        sum_avx = sum_avx + pair_viscosity * gx
                        sum_avy = sum_avy + pair_viscosity * gy
#endif
#if WITH_AV && ENERGY
                        ! a fluid pair is met from both ends: half of it here
                        sum_av_power = sum_av_power &
                            + (1.0_wp - 0.5_wp * fluid_weight(j)) * pair_viscosity * div_ij
#endif
#if WITH_VISCOSITY == 1
                        ! (rho_i + rho_j) / 2 pi_ij, pi_ij on the viscous velocities; r = 0
                        ! gives 0, not 0 / 0
                        du_viscous = u_viscous(j) - u_i_viscous
                        dv_viscous = v_viscous(j) - v_i_viscous
                        pair_laminar = -0.5_wp * (rhoi + rho(j)) &
                            * (du_viscous * dx + dv_viscous * dy) / max(r2, tiny(r2))
                        sum_lvx = sum_lvx + pair_laminar * gx
                        sum_lvy = sum_lvy + pair_laminar * gy
#endif
#if WITH_VISCOSITY == 1 && ENERGY
                        ! its power on the pair's relative velocity, the boundary's taken
                        ! with the wall's own velocity (as the artificial viscosity's)
                        sum_lv_power = sum_lv_power &
                            + (1.0_wp - 0.5_wp * fluid_weight(j)) * pair_laminar * div_ij
#endif
#if WITH_VISCOSITY == 2
                        ! (rho_i + rho_j) (x_ij . V_j grad_i W) / r^2 = (rho_i + rho_j) f:
                        ! taken with the sign that makes it >= 0 (f <= 0)
                        pair_laminar = -(rhoi + rho(j)) * f
                        du_viscous = u_viscous(j) - u_i_viscous
                        dv_viscous = v_viscous(j) - v_i_viscous
                        sum_lvx = sum_lvx + pair_laminar * du_viscous
                        sum_lvy = sum_lvy + pair_laminar * dv_viscous
#endif
#if WITH_VISCOSITY == 2 && ENERGY
                        sum_lv_power = sum_lv_power + (1.0_wp - 0.5_wp * fluid_weight(j)) &
                            * pair_laminar * (du_viscous * du_ij + dv_viscous * dv_ij)
#endif
#if DIFFUSION_FORM > 0
                        ! psi_ij . grad W, psi_ij = 2 (rho_j - rho_i) (x_j - x_i) / r^2 [- gradients];
                        ! (x_j - x_i) . V_j grad W / r^2 = -f since grad W is along x_i - x_j
                        pair_diffusion = -2.0_wp * (rho(j) - rhoi) * f
#endif
#if DIFFUSION_FORM == 2
                        pair_diffusion = pair_diffusion &
                            - ((grad_x_i + grad_rho_x(j)) * gx &
                               + (grad_y_i + grad_rho_y(j)) * gy)
#endif
#if DIFFUSION_FORM > 0
                        sum_diffusion = sum_diffusion + fluid_weight(j) * pair_diffusion
#endif
                    end do
                end do
                acc_x = -sum_px / rhoi + scheme%gravity(1)
                acc_y = -sum_py / rhoi + scheme%gravity(2)
#if WITH_AV
                acc_x = acc_x + av_coeff / rhoi * sum_avx
                acc_y = acc_y + av_coeff / rhoi * sum_avy
#endif
#if WITH_AV && ENERGY
                viscous_rate = viscous_rate + av_coeff * volume(i) * sum_av_power
#endif
#if WITH_VISCOSITY
                acc_x = acc_x + laminar_coeff / rhoi * sum_lvx
                acc_y = acc_y + laminar_coeff / rhoi * sum_lvy
#endif
#if WITH_VISCOSITY && ENERGY
                viscous_rate = viscous_rate + laminar_coeff * volume(i) * sum_lv_power
#endif
#if ENERGY
                wall_rate = wall_rate + volume(i) * sum_wall_power
#endif
                du(i) = acc_x
                dv(i) = acc_y
#if DIFFUSION_FORM > 0
                drho(i) = -rhoi * sum_div + diff_coeff * sum_diffusion
#if ENERGY
                diffusive_rate = diffusive_rate &
                    - volume(i) * p_i / rhoi * diff_coeff * sum_diffusion
#endif
#else
                drho(i) = -rhoi * sum_div
#endif
                max_acceleration = max(max_acceleration, acc_x * acc_x + acc_y * acc_y)
            end do
            !$omp end parallel do
            max_acceleration = sqrt(max_acceleration)
            dissipation = [viscous_rate, diffusive_rate, wall_rate]
        end subroutine pair_loop

    end subroutine RATES_NAME
