! How flat can the cost per particle of binning be from N = 1e4 to 1e6 on this
! machine? (issue 2). A standalone counting sort of a lattice of particles already in
! cell order, as every step sees them, two ways:
!   from positions:  cell index from x, y, histogram, prefix sum, stable scatter of
!                    the order and the cell of each sorted position (what the core does);
!   from cells:      the same with the cell index given (the least a binning can read:
!                    what a cell index computed by the corrector would leave), no cell_of.
! Minimum over blocks of repeats, so that a neighbour's burst on a shared machine does
! not count. Build and run:
!     gfortran -O3 benchmarks/binning_bandwidth.f90 -o /tmp/binning_bandwidth
!     /tmp/binning_bandwidth
program binning_bandwidth
    implicit none
    integer, parameter :: wp = kind(1.0d0)
    integer, parameter :: n_blocks = 7
    integer, parameter :: sizes(3) = [10000, 100000, 1000000]
    integer :: t, n, nx, ny, n_cells_x, n_cells, i, block, rep, n_repeat
    real(wp), allocatable :: x(:), y(:)
    integer, allocatable :: cell(:), count(:), cell_start(:), order(:), cell_of(:)
    real(wp) :: width, best_positions, best_cells, cost(3, 2)

    ! lattice spacing 1, cells 1.4 wide: about two particles per cell, as the core's
    ! cells of half the search radius hold
    width = 1.4_wp
    do t = 1, size(sizes)
        nx = int(sqrt(2.0_wp * sizes(t)))
        ny = sizes(t) / nx
        n = nx * ny
        n_cells_x = int(nx / width) + 3
        n_cells = n_cells_x * (int(ny / width) + 3)
        allocate (x(n), y(n), cell(n), order(n), cell_of(n))
        allocate (count(n_cells), cell_start(n_cells + 1))
        do i = 1, n
            x(i) = mod(i - 1, nx) + 0.5_wp
            y(i) = (i - 1) / nx + 0.5_wp
        end do
        ! into cell order, as the step loop leaves the particles
        call bin_from_positions(n, n_cells, n_cells_x, 1.0_wp / width, x, y, cell, &
                                count, cell_start, order, cell_of)
        x = x(order)
        y = y(order)
        n_repeat = max(1, 2000000 / n)
        best_positions = huge(1.0_wp)
        best_cells = huge(1.0_wp)
        do block = 1, n_blocks
            best_positions = min(best_positions, seconds_from_positions())
            best_cells = min(best_cells, seconds_from_cells())
        end do
        cost(t, :) = [best_positions, best_cells] / n * 1.0e9_wp
        print '(a, i8, a, f6.2, a, f6.2, a, i0, a)', 'N = ', n, ':  from positions ', &
            cost(t, 1), ' ns/particle,  from cells ', cost(t, 2), &
            ' ns/particle   (check ', order(n / 2), ')'
        deallocate (x, y, cell, order, cell_of, count, cell_start)
    end do
    print '(a, f5.2, a, f5.2, a)', 'largest over smallest across N: from positions ', &
        maxval(cost(:, 1)) / minval(cost(:, 1)), 'x,  from cells ', &
        maxval(cost(:, 2)) / minval(cost(:, 2)), 'x'

contains

    ! the arrays go in as explicit-shape dummies: through host association gfortran
    ! reads them via descriptors, which slowed the small case 2x (a flatter, false spread)
    real(wp) function seconds_from_positions() result(seconds)
        real(wp) :: started
        started = clock()
        do rep = 1, n_repeat
            call bin_from_positions(n, n_cells, n_cells_x, 1.0_wp / width, x, y, cell, &
                                    count, cell_start, order, cell_of)
        end do
        seconds = (clock() - started) / n_repeat
    end function seconds_from_positions

    real(wp) function seconds_from_cells() result(seconds)
        real(wp) :: started
        started = clock()
        do rep = 1, n_repeat
            call bin_from_cells(n, n_cells, cell, count, cell_start, order)
        end do
        seconds = (clock() - started) / n_repeat
    end function seconds_from_cells

    subroutine bin_from_positions(n, n_cells, n_cells_x, inverse_width, x, y, cell, count, &
                                  cell_start, order, cell_of)
        integer, intent(in) :: n, n_cells, n_cells_x
        real(wp), intent(in) :: inverse_width, x(n), y(n)
        integer, intent(inout) :: cell(n), count(n_cells), cell_start(n_cells + 1)
        integer, intent(inout) :: order(n), cell_of(n)
        integer :: i, c, position
        count = 0
        do i = 1, n
            c = 1 + int(x(i) * inverse_width) + n_cells_x * int(y(i) * inverse_width)
            cell(i) = c
            count(c) = count(c) + 1
        end do
        call prefix_sum(n_cells, count, cell_start)
        do i = 1, n
            c = cell(i)
            position = count(c)
            count(c) = position + 1
            order(position) = i
            cell_of(position) = c
        end do
    end subroutine bin_from_positions

    subroutine bin_from_cells(n, n_cells, cell, count, cell_start, order)
        integer, intent(in) :: n, n_cells, cell(n)
        integer, intent(inout) :: count(n_cells), cell_start(n_cells + 1), order(n)
        integer :: i, c, position
        count = 0
        do i = 1, n
            count(cell(i)) = count(cell(i)) + 1
        end do
        call prefix_sum(n_cells, count, cell_start)
        do i = 1, n
            c = cell(i)
            position = count(c)
            count(c) = position + 1
            order(position) = i
        end do
    end subroutine bin_from_cells

    !> cell_start from the counts; count(c) becomes the next free slot of cell c
    subroutine prefix_sum(n_cells, count, cell_start)
        integer, intent(in) :: n_cells
        integer, intent(inout) :: count(n_cells), cell_start(n_cells + 1)
        integer :: c
        cell_start(1) = 1
        do c = 1, n_cells
            cell_start(c + 1) = cell_start(c) + count(c)
        end do
        count = cell_start(1:n_cells)
    end subroutine prefix_sum

    real(wp) function clock()
        integer(kind=8) :: ticks, rate
        call system_clock(ticks, rate)
        clock = real(ticks, wp) / real(rate, wp)
    end function clock

end program binning_bandwidth
