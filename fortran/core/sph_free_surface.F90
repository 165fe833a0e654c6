!> The free surface, as the particles see it: the smallest eigenvalue lambda of
!> B_i = sum_j (x_j - x_i) (x) grad_i W_ij V_j (Marrone et al. 2010, JCP 229) is about 1
!> inside the fluid, 1/2 on a flat surface and near 0 for a lone particle. The particle
!> shifting (sph_shifting) and the tensile-instability control (sph_rates_loop.inc)
!> both treat the particles within a kernel support of the surface apart.
module sph_free_surface
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_gradient_factor, kernel_support_factor
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t, KIND_FLUID
    use sph_cell_list, only: cell_list_t, neighbour_segments, MAX_SEGMENTS
    implicit none
    private

    public :: surface_measure, mark_bulk, lattice_volume
    public :: LAMBDA_BULK, LAMBDA_SPLASH

    !> lambda from which a particle counts as inside the fluid (Marrone et al. 2010
    !> scan the region below 0.75 for the surface)
    real(wp), parameter :: LAMBDA_BULK = 0.75_wp
    !> lambda below which a particle is a splash and is not shifted (Sun et al. 2017)
    real(wp), parameter :: LAMBDA_SPLASH = 0.4_wp

contains

    !> lambda_i, the smallest eigenvalue of (the symmetric part of) B_i, into
    !> real_scratch (1 for boundary particles); and B_i's inverse applied to the
    !> colour gradient, the outward normal, into shift_x, shift_y (unnormalised).
    subroutine surface_measure(state, cells, scheme)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h, support2, sx, sy, dx, dy, r2, f, gx, gy, sum_gx, sum_gy
        real(wp) :: b11, b12, b21, b22, trace, gap, det

        ! boundary particles count as inside
        !$omp parallel do default(none) shared(state) private(i) schedule(static)
        do i = 1, state%n
            state%real_scratch(i) = 1.0_wp
        end do
        !$omp end parallel do
        h = scheme%h
        support2 = (kernel_support_factor(scheme%kernel) * h)**2
        !$omp parallel do default(none) schedule(static) shared(state, cells, scheme, h, support2) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y, sx, sy) &
        !$omp private(dx, dy, r2, f, gx, gy, sum_gx, sum_gy, b11, b12, b21, b22, trace, gap, det)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            sum_gx = 0.0_wp
            sum_gy = 0.0_wp
            b11 = 0.0_wp
            b12 = 0.0_wp
            b21 = 0.0_wp
            b22 = 0.0_wp
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    ! grad_i W_ij = F (x_i - x_j)
                    f = kernel_gradient_factor(scheme%kernel, sqrt(r2), h) &
                        * lattice_volume(state, scheme, j)
                    gx = f * dx
                    gy = f * dy
                    sum_gx = sum_gx + gx
                    sum_gy = sum_gy + gy
                    ! B = sum (x_j - x_i) (x) grad_i W_ij V_j
                    b11 = b11 - dx * gx
                    b12 = b12 - dx * gy
                    b21 = b21 - dy * gx
                    b22 = b22 - dy * gy
                end do
            end do
            trace = 0.5_wp * (b11 + b22)
            gap = sqrt(0.25_wp * (b11 - b22)**2 + (0.5_wp * (b12 + b21))**2)
            state%real_scratch(i) = trace - gap
            ! n = -B^-1 sum grad W V, the renormalised colour gradient
            det = b11 * b22 - b12 * b21
            if (abs(det) > 1.0e-6_wp) then
                state%shift_x(i) = -(b22 * sum_gx - b12 * sum_gy) / det
                state%shift_y(i) = -(-b21 * sum_gx + b11 * sum_gy) / det
            else
                state%shift_x(i) = -sum_gx
                state%shift_y(i) = -sum_gy
            end if
        end do
        !$omp end parallel do
    end subroutine surface_measure

    !> state%bulk(i) = 1 for a fluid particle with no fluid particle below LAMBDA_BULK
    !> within its support (itself included), 0 otherwise; lambda is computed here (into
    !> real_scratch, with the normals in shift_x, shift_y: all three are scratch).
    subroutine mark_bulk(state, cells, scheme)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: support2, sx, sy, dx, dy, r2, nearest_lambda

        ! the fluid's volumes in the sorted order: the sort does not carry them, and the
        ! rates set them only later in the step (lambda read stale or unset ones)
        !$omp parallel do default(none) shared(state) private(k, i) schedule(static)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            state%volume(i) = state%m(i) / state%rho(i)
        end do
        !$omp end parallel do
        call surface_measure(state, cells, scheme)
        support2 = (kernel_support_factor(scheme%kernel) * scheme%h)**2
        !$omp parallel do default(none) schedule(static) shared(state, cells, support2) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y, sx, sy) &
        !$omp private(dx, dy, r2, nearest_lambda)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            nearest_lambda = state%real_scratch(i)
#include "sph_stencil_pairs.inc"
                    nearest_lambda = min(nearest_lambda, state%real_scratch(j))
                end do
            end do
            state%bulk(i) = merge(1, 0, nearest_lambda >= LAMBDA_BULK)
        end do
        !$omp end parallel do
    end subroutine mark_bulk

    !> The volume particle j fills in the lattice: m / rho for fluid; for boundary
    !> particles their area, m / rho0 (the Adami density of a wall particle grows with
    !> the pressure it mirrors, and its m / rho with it would read the wall under
    !> hydrostatic pressure as a sparse region and draw the fluid into it).
    pure real(wp) function lattice_volume(state, scheme, j)
        type(particle_state_t), intent(in) :: state
        type(scheme_t), intent(in) :: scheme
        integer, intent(in) :: j
        if (state%kind(j) == KIND_FLUID) then
            lattice_volume = state%volume(j)
        else
            lattice_volume = state%m(j) / scheme%rho0
        end if
    end function lattice_volume


end module sph_free_surface
