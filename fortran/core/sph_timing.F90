!> Timings of the core's passes for the benchmarks, measured inside Fortran so that
!> no Python overhead enters: binning into the cell list, the full cell sort (binning
!> and reordering every particle array), one full rate evaluation, and the floor
!> of a rate evaluation, a bare loop over the same pairs computing only the distance
!> and the kernel gradient.
module sph_timing
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_support_factor
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t
    use sph_cell_list, only: cell_list_t, neighbour_segments, sort_into_cells, bounding_box, &
                             MAX_SEGMENTS
    use sph_rates, only: compute_rates
    use sph_integrator, only: sort_particles, cell_skin, wall_clock
    implicit none
    private

    public :: time_passes

contains

    !> Seconds per call of each pass, averaged over n_repeat calls; `checksum` keeps
    !> the floor loop from being optimised away.
    subroutine time_passes(state, cells, scheme, n_repeat, bin_seconds, sort_seconds, &
                           rates_seconds, floor_seconds, checksum, status)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(inout) :: cells
        type(scheme_t), intent(in) :: scheme
        integer, intent(in) :: n_repeat
        real(wp), intent(out) :: bin_seconds, sort_seconds, rates_seconds, floor_seconds
        real(wp), intent(out) :: checksum
        integer, intent(out) :: status
        real(wp) :: started, max_acceleration, extent_lo(2), extent_hi(2)
        integer :: k

        ! a step bins particles that the previous step left in cell order, with the
        ! cells of a step with every particle at rest, and with their bounding box,
        ! which the step loop has from the corrector and the body motion
        call sort_particles(state, cells, scheme, 0.0_wp, status)
        if (status /= 0) return
        call bounding_box(state%x(1:state%n), state%y(1:state%n), extent_lo, extent_hi)
        started = wall_clock()
        do k = 1, n_repeat
            call sort_into_cells(cells, state%x(1:state%n), state%y(1:state%n), status, &
                                 cells%search_radius + cell_skin(scheme, 0.0_wp), &
                                 extent_lo, extent_hi)
            if (status /= 0) return
        end do
        bin_seconds = (wall_clock() - started) / n_repeat

        started = wall_clock()
        do k = 1, n_repeat
            call sort_particles(state, cells, scheme, 0.0_wp, status, extent_lo, extent_hi)
            if (status /= 0) return
        end do
        sort_seconds = (wall_clock() - started) / n_repeat

        started = wall_clock()
        do k = 1, n_repeat
            call compute_rates(state, cells, scheme, max_acceleration)
        end do
        rates_seconds = (wall_clock() - started) / n_repeat

        checksum = 0.0_wp
        started = wall_clock()
        do k = 1, n_repeat
            checksum = checksum + floor_pass(state, cells, scheme)
        end do
        floor_seconds = (wall_clock() - started) / n_repeat
    end subroutine time_passes

    !> The same pair loop as the rates (fluid particles, cell segments, support test,
    !> schedule), doing only r and grad W. Wendland C2 inline, as the rates' default.
    real(wp) function floor_pass(state, cells, scheme) result(total)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        integer :: k, i, j, s, n_segments, segments_cell
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h, support2, sx, sy, dx, dy, r2, f, gx, gy, t, norm
        real(wp), parameter :: pi = 3.141592653589793238462643383279502884_wp

        h = scheme%h
        support2 = (kernel_support_factor(scheme%kernel) * h)**2
        norm = -35.0_wp / (4.0_wp * pi * h**4)
        total = 0.0_wp
        segments_cell = 0
        !$omp parallel do default(none) schedule(dynamic, 64) &
        !$omp shared(state, cells, h, support2, norm) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y) &
        !$omp firstprivate(segments_cell) &
        !$omp private(sx, sy, dx, dy, r2, f, gx, gy, t) reduction(+: total)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            gx = 0.0_wp
            gy = 0.0_wp
#define STENCIL_CACHED
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    t = max(1.0_wp - 0.5_wp * sqrt(r2) / h, 0.0_wp)
                    f = norm * t**3
                    gx = gx + f * dx
                    gy = gy + f * dy
                end do
            end do
            state%du(i) = gx
            state%dv(i) = gy
            total = total + gx + gy
        end do
        !$omp end parallel do
    end function floor_pass

end module sph_timing
