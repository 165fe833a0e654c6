! The passes of one rate evaluation that evaluate the kernel per pair, for one kernel.
! Set before including: KERNEL_SHAPE, KERNEL_GRADIENT_SHAPE, KERNEL_SIGMA, SUPPORT_FACTOR and the
! names BOUNDARY_NAME, GRADIENT_NAME, DISPATCH_NAME and the thirty-six RATES_* names (six sets
! of terms, each without the laminar viscosity, with its Monaghan-Cleary (_VISC) and its
! Morris (_MORRIS) form, and each without and with the energy accounting).

    !> Adami, Hu & Adams (2012): boundary pressure extrapolated from the fluid,
    !> p_w = [sum p_f W + (g - a_w) . sum rho_f (x_w - x_f) W] / sum W, and the
    !> boundary density from the inverse equation of state. The viscous terms see the
    !> boundary move with velocities made from the Shepard fluid velocity u_f: its
    !> mirror, tangential part kept, normal part (relative to the wall's own velocity
    !> u_w) reflected, so that walls resist penetration without shear (u_slip, for the
    !> artificial viscosity always, and u_viscous for free-slip walls); for no-slip
    !> walls u_viscous is 2 u_w - u_f (Adami et al. 2012), so that the fluid's velocity,
    !> continued into the wall, vanishes at its surface. Only the laminar term sees
    !> that: the artificial viscosity's coefficient, alpha h c0 / 8 as a viscosity,
    !> is 100 times water's at a model's scale, and as wall friction it slowed the
    !> Martin & Moyce front below the experiment.
    subroutine BOUNDARY_NAME(state, cells, scheme)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments, segments_cell
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h_inv, support2, sx, sy, dx, dy, r2, w
        real(wp) :: sum_w, sum_pw, sum_rx, sum_ry, sum_uw, sum_vw, p_w, rel_u, rel_v, normal_rel

        ! the kernel's normalisation cancels in the ratio
        h_inv = 1.0_wp / scheme%h
        support2 = (SUPPORT_FACTOR * scheme%h)**2
        segments_cell = 0
        !$omp parallel do default(none) schedule(dynamic, 64) &
        !$omp shared(state, cells, scheme, h_inv, support2) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y) &
        !$omp firstprivate(segments_cell) &
        !$omp private(sx, sy, dx, dy, r2, w, sum_w, sum_pw, sum_rx, sum_ry, p_w) &
        !$omp private(sum_uw, sum_vw, rel_u, rel_v, normal_rel)
        do k = 1, state%n_boundary
            i = state%boundary_index(k)
            sum_w = 0.0_wp
            sum_pw = 0.0_wp
            sum_rx = 0.0_wp
            sum_ry = 0.0_wp
            sum_uw = 0.0_wp
            sum_vw = 0.0_wp
            ! dx, dy: x_w - x_f
#define STENCIL_CACHED
#define STENCIL_SKIP_DRY
#include "sph_stencil_pairs.inc"
                    w = KERNEL_SHAPE(sqrt(r2) * h_inv) * state%fluid_weight(j)
                    sum_w = sum_w + w
                    sum_pw = sum_pw + state%p(j) * w
                    sum_rx = sum_rx + state%rho(j) * dx * w
                    sum_ry = sum_ry + state%rho(j) * dy * w
                    sum_uw = sum_uw + state%u(j) * w
                    sum_vw = sum_vw + state%v(j) * w
                end do
            end do
            if (sum_w > 0.0_wp) then
                ! the water's pressure continued into the wall, where it cavitates too
                p_w = max(scheme%cavitation_pressure, &
                          (sum_pw + (scheme%gravity(1) - state%ax(i)) * sum_rx &
                           + (scheme%gravity(2) - state%ay(i)) * sum_ry) / sum_w)
                rel_u = sum_uw / sum_w - state%u(i)
                rel_v = sum_vw / sum_w - state%v(i)
                normal_rel = rel_u * state%normal_x(i) + rel_v * state%normal_y(i)
                state%u_slip(i) = state%u(i) + rel_u - 2.0_wp * normal_rel * state%normal_x(i)
                state%v_slip(i) = state%v(i) + rel_v - 2.0_wp * normal_rel * state%normal_y(i)
                if (scheme%walls == WALLS_NO_SLIP) then
                    ! 2 u_w - u_f: the fluid's velocity relative to the wall reversed
                    state%u_viscous(i) = state%u(i) - rel_u
                    state%v_viscous(i) = state%v(i) - rel_v
                else
                    state%u_viscous(i) = state%u_slip(i)
                    state%v_viscous(i) = state%v_slip(i)
                end if
                state%rho(i) = tait_density(p_w, scheme%rho0, scheme%c0, scheme%gamma)
            else
                ! a dry wall (most of a dam-break tank): at rest density, no pow()
                p_w = 0.0_wp
                state%u_viscous(i) = state%u(i)
                state%v_viscous(i) = state%v(i)
                state%u_slip(i) = state%u(i)
                state%v_slip(i) = state%v(i)
                state%rho(i) = scheme%rho0
            end if
            state%p(i) = p_w
            state%volume(i) = state%m(i) / state%rho(i)
        end do
        !$omp end parallel do
    end subroutine BOUNDARY_NAME

    !> Renormalised density gradient over the fluid, <grad rho>_i = M_i^-1 sum_j
    !> (rho_j - rho_i) grad_i W_ij V_j with M_i = sum_j grad_i W_ij (x) (x_j - x_i) V_j;
    !> zero where M_i is near singular (isolated particles).
    subroutine GRADIENT_NAME(state, cells, scheme)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments, segments_cell
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h_inv, gradient_norm, support2, sx, sy, dx, dy, r2, f, rhoi, drho_ij
        real(wp) :: m11, m12, m22, bx, by, det

        h_inv = 1.0_wp / scheme%h
        gradient_norm = KERNEL_SIGMA * h_inv**4
        support2 = (SUPPORT_FACTOR * scheme%h)**2
        segments_cell = 0
        !$omp parallel do default(none) schedule(dynamic, 64) &
        !$omp shared(state, cells, scheme, h_inv, gradient_norm, support2) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y) &
        !$omp firstprivate(segments_cell) &
        !$omp private(sx, sy, dx, dy, r2, f, rhoi, drho_ij, m11, m12, m22, bx, by, det)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            rhoi = state%rho(i)
            m11 = 0.0_wp
            m12 = 0.0_wp
            m22 = 0.0_wp
            bx = 0.0_wp
            by = 0.0_wp
#define STENCIL_CACHED
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    f = KERNEL_GRADIENT_SHAPE(sqrt(r2) * h_inv) * state%volume(j) &
                        * state%fluid_weight(j)
                    ! grad W = f (dx, dy), x_j - x_i = -(dx, dy); M is symmetric
                    m11 = m11 - f * dx * dx
                    m12 = m12 - f * dx * dy
                    m22 = m22 - f * dy * dy
                    drho_ij = state%rho(j) - rhoi
                    bx = bx + drho_ij * f * dx
                    by = by + drho_ij * f * dy
                end do
            end do
            ! f above lacks gradient_norm; it cancels in M^-1 b but not in det
            det = (m11 * m22 - m12 * m12) * gradient_norm**2
            if (abs(det) > 1.0e-2_wp) then
                state%grad_rho_x(i) = (m22 * bx - m12 * by) / (m11 * m22 - m12 * m12)
                state%grad_rho_y(i) = (-m12 * bx + m11 * by) / (m11 * m22 - m12 * m12)
            else
                state%grad_rho_x(i) = 0.0_wp
                state%grad_rho_y(i) = 0.0_wp
            end if
        end do
        !$omp end parallel do
    end subroutine GRADIENT_NAME

    !> The pair loop compiled for the scheme's terms; with `dissipation` present, the
    !> one that also sums the energy each stabilising and viscous term takes out and
    !> the wall condition's work.
    subroutine DISPATCH_NAME(state, cells, scheme, max_acceleration, dissipation)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(out) :: max_acceleration
        real(wp), intent(out), optional :: dissipation(3)
        logical :: with_av

        if (state%n_boundary > 0) call BOUNDARY_NAME(state, cells, scheme)
        if (scheme%diffusion == DIFFUSION_ANTUONO) call GRADIENT_NAME(state, cells, scheme)
        with_av = scheme%alpha > 0.0_wp
#define SET_ARGUMENTS state, cells, scheme, max_acceleration, dissipation
        if (present(dissipation)) then
            if (scheme%viscosity > 0.0_wp .and. scheme%viscous_form == VISCOUS_MORRIS) then
#define ENERGY 1
#define WITH_VISCOSITY 2
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
            else if (scheme%viscosity > 0.0_wp) then
#define WITH_VISCOSITY 1
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
            else
#define WITH_VISCOSITY 0
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#undef ENERGY
            end if
            return
        end if
#undef SET_ARGUMENTS
#define SET_ARGUMENTS state, cells, scheme, max_acceleration
#define ENERGY 0
        if (scheme%viscosity > 0.0_wp .and. scheme%viscous_form == VISCOUS_MORRIS) then
#define WITH_VISCOSITY 2
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
        else if (scheme%viscosity > 0.0_wp) then
#define WITH_VISCOSITY 1
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
        else
#define WITH_VISCOSITY 0
#include "sph_rates_set_names.inc"
#include "sph_rates_dispatch_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
        end if
#undef ENERGY
#undef SET_ARGUMENTS
    end subroutine DISPATCH_NAME

! every loop: each set of terms, without and with the energy accounting, without the
! laminar viscosity and with each of its forms
#define ENERGY 0
#define WITH_VISCOSITY 0
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#define WITH_VISCOSITY 1
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#define WITH_VISCOSITY 2
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#undef ENERGY
#define ENERGY 1
#define WITH_VISCOSITY 0
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#define WITH_VISCOSITY 1
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#define WITH_VISCOSITY 2
#include "sph_rates_set_names.inc"
#include "sph_rates_loop_set.inc"
#include "sph_rates_set_unnames.inc"
#undef WITH_VISCOSITY
#undef ENERGY
