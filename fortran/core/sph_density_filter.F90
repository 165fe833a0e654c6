!> Density re-initialisation (Colagrossi & Landrini 2003): the density of each fluid
!> particle is replaced by a Shepard (zeroth-order) or MLS (first-order) kernel
!> average over the fluid. Called every few steps, so the generic kernel is used.
module sph_density_filter
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_value, kernel_support_factor
    use sph_scheme, only: scheme_t, REINIT_SHEPARD, REINIT_MLS
    use sph_particles, only: particle_state_t
    use sph_cell_list, only: cell_list_t, neighbour_segments, MAX_SEGMENTS
    implicit none
    private

    public :: filter_density

contains

    subroutine filter_density(state, cells, scheme)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h, support2, sx, sy, dx, dy, r2, w, vw
        real(wp) :: a(3, 3), beta(3), sum_mw, sum_vw
        logical :: use_mls, solved

        h = scheme%h
        support2 = (kernel_support_factor(scheme%kernel) * h)**2
        use_mls = scheme%reinit == REINIT_MLS
        !$omp parallel do default(none) schedule(static) &
        !$omp shared(state, cells, scheme, h, support2, use_mls) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y) &
        !$omp private(sx, sy, dx, dy, r2, w, vw, a, beta, sum_mw, sum_vw, solved)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            a = 0.0_wp
            sum_mw = 0.0_wp
            sum_vw = 0.0_wp
#include "sph_stencil_pairs.inc"
                    w = kernel_value(scheme%kernel, sqrt(r2), h) * state%fluid_weight(j)
                    vw = w * state%m(j) / state%rho(j)
                    sum_mw = sum_mw + state%m(j) * w
                    sum_vw = sum_vw + vw
                    if (use_mls) then
                        a(1, 1) = a(1, 1) + vw
                        a(1, 2) = a(1, 2) + vw * dx
                        a(1, 3) = a(1, 3) + vw * dy
                        a(2, 2) = a(2, 2) + vw * dx * dx
                        a(2, 3) = a(2, 3) + vw * dx * dy
                        a(3, 3) = a(3, 3) + vw * dy * dy
                    end if
                end do
            end do
            solved = .false.
            if (use_mls) then
                a(2, 1) = a(1, 2)
                a(3, 1) = a(1, 3)
                a(3, 2) = a(2, 3)
                call solve_first_column(a, beta, solved)
            end if
            if (solved) then
                state%real_scratch(i) = mls_density(i, beta)
            else
                state%real_scratch(i) = sum_mw / sum_vw
            end if
        end do
        !$omp end parallel do

        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            state%rho(i) = state%real_scratch(i)
        end do

    contains

        !> rho_i = sum_j m_j W_ij [beta_0 + beta_1 (x_i - x_j) + beta_2 (y_i - y_j)]
        real(wp) function mls_density(i, beta) result(rho)
            integer, intent(in) :: i
            real(wp), intent(in) :: beta(3)
            ! its own loop variables, hiding the host's: called inside the parallel
            ! loop, it might see the host's originals, not the thread's private copies
            integer :: j, s, n_segments
            integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
            real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS), sx, sy, dx, dy, r2, w
            rho = 0.0_wp
#include "sph_stencil_pairs.inc"
                    w = kernel_value(scheme%kernel, sqrt(r2), h) * state%fluid_weight(j)
                    rho = rho + state%m(j) * w * (beta(1) + beta(2) * dx + beta(3) * dy)
                end do
            end do
        end function mls_density

    end subroutine filter_density

    !> beta = A^-1 e_1 for the symmetric 3x3 MLS moment matrix, by cofactors;
    !> solved = .false. when A is too ill-conditioned (few or aligned neighbours).
    pure subroutine solve_first_column(a, beta, solved)
        real(wp), intent(in) :: a(3, 3)
        real(wp), intent(out) :: beta(3)
        logical, intent(out) :: solved
        real(wp) :: det, c11, c12, c13
        c11 = a(2, 2) * a(3, 3) - a(2, 3) * a(3, 2)
        c12 = -(a(2, 1) * a(3, 3) - a(2, 3) * a(3, 1))
        c13 = a(2, 1) * a(3, 2) - a(2, 2) * a(3, 1)
        det = a(1, 1) * c11 + a(1, 2) * c12 + a(1, 3) * c13
        solved = abs(det) > 1.0e-6_wp * abs(a(1, 1) * c11) .and. abs(det) > tiny(det)
        beta = 0.0_wp
        if (solved) beta = [c11, c12, c13] / det
    end subroutine solve_first_column

end module sph_density_filter
