!> Checks of the discrete operators through the real cell list, used by the Fortran
!> test driver and by pytest: neighbour census and kernel-gradient moments.
module sph_diagnostics
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_gradient_factor, kernel_support_factor
    use sph_cell_list, only: cell_list_t, allocate_cell_list, sort_into_cells, &
                             neighbour_segments, wrap_periodic, MAX_SEGMENTS
    implicit none
    private

    public :: count_neighbours, gradient_moments

contains

    !> For each particle (input order): the number of others within `radius` and the
    !> sum of their input indices. status /= 0 when the box cannot hold the particles.
    subroutine count_neighbours(x, y, radius, box_lo, box_hi, periodic, counts, index_sums, &
                                status)
        real(wp), intent(in) :: x(:), y(:), radius, box_lo(2), box_hi(2)
        logical, intent(in) :: periodic(2)
        integer, intent(out) :: counts(:), status
        real(wp), intent(out) :: index_sums(:)
        type(cell_list_t) :: cells
        real(wp), allocatable :: xs(:), ys(:)
        integer :: i, j, s, n, n_segments, a, b
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS), dx, dy, r2, support2

        n = size(x)
        call allocate_cell_list(cells, n, radius, box_lo, box_hi, periodic, status)
        if (status /= 0) return
        xs = x
        ys = y
        call wrap_periodic(cells, xs, ys)
        ! a hair wider than the radius: binning may put a particle on a face either side
        call sort_into_cells(cells, xs, ys, status, radius * (1.0_wp + 1.0e-9_wp))
        if (status /= 0) return
        xs = xs(cells%order)
        ys = ys(cells%order)
        support2 = radius * radius
        counts = 0
        index_sums = 0.0_wp
        do i = 1, n
            a = cells%order(i)
            ! rounded as the brute-force references are, so that the census is exact
#define STENCIL_X xs
#define STENCIL_Y ys
#define STENCIL_SHIFT_LAST
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    b = cells%order(j)
                    counts(a) = counts(a) + 1
                    index_sums(a) = index_sums(a) + real(b, wp)
                end do
            end do
        end do
    end subroutine count_neighbours

    !> sum_j V_j grad_i W_ij (should vanish in a full support) and
    !> M_i = sum_j V_j grad_i W_ij (x) (x_j - x_i) (should be the identity).
    subroutine gradient_moments(kernel, h, x, y, volume, box_lo, box_hi, periodic, &
                                gradient_x, gradient_y, m11, m12, m21, m22, status)
        integer, intent(in) :: kernel
        real(wp), intent(in) :: h, x(:), y(:), volume(:), box_lo(2), box_hi(2)
        logical, intent(in) :: periodic(2)
        real(wp), intent(out) :: gradient_x(:), gradient_y(:), m11(:), m12(:), m21(:), m22(:)
        integer, intent(out) :: status
        type(cell_list_t) :: cells
        real(wp), allocatable :: xs(:), ys(:), vs(:)
        integer :: i, j, s, n, n_segments, a
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS), dx, dy, r2, f, radius
        real(wp) :: support2

        n = size(x)
        radius = kernel_support_factor(kernel) * h
        call allocate_cell_list(cells, n, radius, box_lo, box_hi, periodic, status)
        if (status /= 0) return
        xs = x
        ys = y
        call wrap_periodic(cells, xs, ys)
        ! a hair wider than the radius: binning may put a particle on a face either side
        call sort_into_cells(cells, xs, ys, status, radius * (1.0_wp + 1.0e-9_wp))
        if (status /= 0) return
        xs = xs(cells%order)
        ys = ys(cells%order)
        vs = volume(cells%order)
        support2 = radius * radius
        do i = 1, n
            a = cells%order(i)
            gradient_x(a) = 0.0_wp
            gradient_y(a) = 0.0_wp
            m11(a) = 0.0_wp
            m12(a) = 0.0_wp
            m21(a) = 0.0_wp
            m22(a) = 0.0_wp
            ! rounded as in count_neighbours
#define STENCIL_X xs
#define STENCIL_Y ys
#define STENCIL_SHIFT_LAST
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    f = kernel_gradient_factor(kernel, sqrt(r2), h) * vs(j)
                    gradient_x(a) = gradient_x(a) + f * dx
                    gradient_y(a) = gradient_y(a) + f * dy
                    m11(a) = m11(a) - f * dx * dx
                    m12(a) = m12(a) - f * dx * dy
                    m21(a) = m21(a) - f * dy * dx
                    m22(a) = m22(a) - f * dy * dy
                end do
            end do
        end do
    end subroutine gradient_moments

end module sph_diagnostics
