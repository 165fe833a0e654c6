!> Cell-linked list: particles are binned into square-ish cells no smaller than the
!> search radius divided by the subdivision k and sorted by cell (counting sort, O(N)),
!> so that each row of the (2k + 1) x (2k + 1) neighbouring cells is one contiguous
!> index range. With k = 2 the cells a particle searches cover 6.25 r^2 instead of
!> 9 r^2 (the support disc is 3.14 r^2): fewer candidate pairs fail the distance test.
!> Periodic directions wrap, with a per-segment shift so that the pair loop never
!> tests for periodicity.
module sph_cell_list
    use sph_kinds, only: wp, ip
    implicit none
    private

    public :: cell_list_t, MAX_SEGMENTS
    public :: allocate_cell_list, sort_into_cells, neighbour_segments, cell_of_point
    public :: wrap_periodic, bounding_box, merge_boxes, DEFAULT_SUBDIVISION

    integer, parameter :: MAX_SUBDIVISION = 2
    integer, parameter :: DEFAULT_SUBDIVISION = 2
    integer, parameter :: MAX_SEGMENTS = (2 * MAX_SUBDIVISION + 1)**2

    type :: cell_list_t
        real(wp) :: search_radius = 0.0_wp        ! smallest reach of the cell stencil
        integer :: subdivision = 1                ! k: cells are search_radius / k wide
        real(wp) :: box_lo(2) = 0.0_wp, box_hi(2) = 0.0_wp
        logical :: periodic(2) = .false.
        real(wp) :: period(2) = 0.0_wp
        ! grid of the latest sort
        real(wp) :: origin(2) = 0.0_wp, cell_width(2) = 1.0_wp
        integer :: n_cells(2) = 0
        integer :: capacity = 0
        integer, allocatable :: cell_start(:)   ! first sorted index of each cell, plus sentinel
        integer, allocatable :: cell_of(:)      ! cell of each particle, in sorted order
        integer, allocatable :: order(:)        ! sorted position -> index before the sort
        integer, allocatable :: count(:)
        integer, allocatable :: unsorted_cell(:)
    end type cell_list_t

contains

    !> Size the list for particles inside [box_lo, box_hi] once, so that sorting
    !> never allocates. Non-periodic directions get one padding cell each side.
    !> subdivision: k, 1 or 2 (default DEFAULT_SUBDIVISION).
    subroutine allocate_cell_list(cells, n_particles, search_radius, box_lo, box_hi, &
                                  periodic, status, subdivision)
        type(cell_list_t), intent(inout) :: cells
        integer, intent(in) :: n_particles
        real(wp), intent(in) :: search_radius, box_lo(2), box_hi(2)
        logical, intent(in) :: periodic(2)
        integer, intent(out) :: status
        integer, intent(in), optional :: subdivision
        integer :: d, n_max(2), k

        status = 0
        k = DEFAULT_SUBDIVISION
        if (present(subdivision)) k = subdivision
        if (search_radius <= 0.0_wp .or. any(box_hi <= box_lo) &
            .or. k < 1 .or. k > MAX_SUBDIVISION) then
            status = 1
            return
        end if
        cells%search_radius = search_radius
        cells%subdivision = k
        cells%box_lo = box_lo
        cells%box_hi = box_hi
        cells%periodic = periodic
        cells%period = box_hi - box_lo
        do d = 1, 2
            if (periodic(d)) then
                n_max(d) = int(k * cells%period(d) / search_radius)
                if (n_max(d) < 2 * k + 1) then
                    status = 1       ! a periodic direction must hold the whole stencil
                    return
                end if
            else
                n_max(d) = int(k * (box_hi(d) - box_lo(d)) / search_radius) + 3
            end if
        end do
        cells%capacity = n_max(1) * n_max(2)
        if (allocated(cells%cell_start)) deallocate (cells%cell_start, cells%count)
        if (allocated(cells%cell_of)) deallocate (cells%cell_of, cells%order, cells%unsorted_cell)
        allocate (cells%cell_start(cells%capacity + 1), cells%count(cells%capacity))
        allocate (cells%cell_of(n_particles), cells%order(n_particles))
        allocate (cells%unsorted_cell(n_particles))
    end subroutine allocate_cell_list

    !> Put periodic coordinates back into the box.
    subroutine wrap_periodic(cells, x, y)
        type(cell_list_t), intent(in) :: cells
        real(wp), intent(inout) :: x(:), y(:)
        if (cells%periodic(1)) x = cells%box_lo(1) + modulo(x - cells%box_lo(1), cells%period(1))
        if (cells%periodic(2)) y = cells%box_lo(2) + modulo(y - cells%box_lo(2), cells%period(2))
    end subroutine wrap_periodic

    !> Bin particles and compute the sorting permutation `order`; the caller permutes
    !> its arrays with it. The grid follows the particles' bounding box, so a moving or
    !> growing domain is handled as long as it stays within the allocated box.
    !> The stencil reaches at least `radius` (default: the allocated search radius, which
    !> is the smallest allowed), so the caller can widen it by a skin for this sort.
    !> A caller that knows the bounding box (the step loop gets it from the passes that
    !> move particles) passes it as extent_lo, extent_hi and saves a pass over x and y;
    !> a particle outside it would land in an edge cell, never outside the grid.
    !> status = 1 when the particles do not fit the allocated grid.
    subroutine sort_into_cells(cells, x, y, status, radius, extent_lo, extent_hi)
        type(cell_list_t), intent(inout) :: cells
        real(wp), intent(in) :: x(:), y(:)
        integer, intent(out) :: status
        real(wp), intent(in), optional :: radius, extent_lo(2), extent_hi(2)
        integer :: i, c, n, d, n_total, position
        integer :: cx, cy, k
        real(wp) :: lo(2), hi(2), width, inverse_width(2)

        status = 0
        k = cells%subdivision
        width = cells%search_radius
        if (present(radius)) width = max(radius, cells%search_radius)
        width = width / k
        n = size(x)
        if (present(extent_lo) .and. present(extent_hi)) then
            lo = extent_lo
            hi = extent_hi
        else
            call bounding_box(x, y, lo, hi)
        end if
        ! a particle far outside the box (or not finite) would overflow the cell count
        if (.not. all(ieee_finite_pair(lo, hi))) then
            status = 1
            return
        end if
        do d = 1, 2
            if (.not. cells%periodic(d)) then
                if ((hi(d) - lo(d)) / width + 3.0_wp > real(cells%capacity, wp)) then
                    status = 1
                    return
                end if
            end if
        end do
        do d = 1, 2
            if (cells%periodic(d)) then
                cells%n_cells(d) = int(cells%period(d) / width)
                if (cells%n_cells(d) < 2 * k + 1) then
                    status = 1       ! a periodic direction must hold the whole stencil
                    return
                end if
                cells%cell_width(d) = cells%period(d) / cells%n_cells(d)
                cells%origin(d) = cells%box_lo(d)
            else
                cells%cell_width(d) = width
                cells%n_cells(d) = int((hi(d) - lo(d)) / width) + 3
                cells%origin(d) = lo(d) - width
            end if
        end do
        if (real(cells%n_cells(1), wp) * real(cells%n_cells(2), wp) &
            > real(cells%capacity, wp)) then
            status = 1
            return
        end if
        n_total = cells%n_cells(1) * cells%n_cells(2)
        if (n_total > cells%capacity) then
            status = 1
            return
        end if

        ! multiply by the inverse width: a division per coordinate dominated the cost; a
        ! particle within rounding of a cell face may land on either side, which the
        ! skin (cells wider than the support) makes harmless
        inverse_width = 1.0_wp / cells%cell_width
        cells%count(1:n_total) = 0
        do i = 1, n
            cx = max(0, min(int((x(i) - cells%origin(1)) * inverse_width(1)), &
                            cells%n_cells(1) - 1))
            cy = max(0, min(int((y(i) - cells%origin(2)) * inverse_width(2)), &
                            cells%n_cells(2) - 1))
            c = 1 + cx + cells%n_cells(1) * cy
            cells%unsorted_cell(i) = c
            cells%count(c) = cells%count(c) + 1
        end do
        cells%cell_start(1) = 1
        do c = 1, n_total
            cells%cell_start(c + 1) = cells%cell_start(c) + cells%count(c)
        end do
        ! stable scatter; count(c) becomes the next free slot of cell c
        cells%count(1:n_total) = cells%cell_start(1:n_total)
        do i = 1, n
            c = cells%unsorted_cell(i)
            position = cells%count(c)
            cells%count(c) = position + 1
            cells%order(position) = i
            cells%cell_of(position) = c
        end do
    end subroutine sort_into_cells

    !> Smallest box holding every point; lo > hi when there are none.
    pure subroutine bounding_box(x, y, lo, hi)
        real(wp), intent(in) :: x(:), y(:)
        real(wp), intent(out) :: lo(2), hi(2)
        integer :: i
        lo = huge(1.0_wp)
        hi = -huge(1.0_wp)
        do i = 1, size(x)
            lo(1) = min(lo(1), x(i))
            lo(2) = min(lo(2), y(i))
            hi(1) = max(hi(1), x(i))
            hi(2) = max(hi(2), y(i))
        end do
    end subroutine bounding_box

    !> Grow the box (lo, hi) to hold the box (other_lo, other_hi).
    pure subroutine merge_boxes(lo, hi, other_lo, other_hi)
        real(wp), intent(inout) :: lo(2), hi(2)
        real(wp), intent(in) :: other_lo(2), other_hi(2)
        lo = min(lo, other_lo)
        hi = max(hi, other_hi)
    end subroutine merge_boxes

    pure elemental logical function ieee_finite_pair(a, b)
        real(wp), intent(in) :: a, b
        ieee_finite_pair = abs(a) <= huge(a) .and. abs(b) <= huge(b)
    end function ieee_finite_pair

    !> Index ranges (and coordinate shifts to add to x_j, y_j) that hold every
    !> particle within the search radius of a particle in `cell`: one range per row of
    !> the stencil, split into single cells only where a periodic x-direction wraps.
    pure subroutine neighbour_segments(cells, cell, n_segments, first, last, shift_x, shift_y)
        type(cell_list_t), intent(in) :: cells
        integer, intent(in) :: cell
        integer, intent(out) :: n_segments
        integer, intent(out) :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp), intent(out) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        integer :: nx, ny, cx, cy, k, row, dy_cell, dx_cell, col
        real(wp) :: sy, sx

        nx = cells%n_cells(1)
        ny = cells%n_cells(2)
        k = cells%subdivision
        cx = mod(cell - 1, nx)
        cy = (cell - 1) / nx
        n_segments = 0
        do dy_cell = -k, k
            row = cy + dy_cell
            sy = 0.0_wp
            if (row < 0 .or. row >= ny) then
                if (.not. cells%periodic(2)) cycle
                if (row < 0) then
                    row = row + ny
                    sy = -cells%period(2)
                else
                    row = row - ny
                    sy = cells%period(2)
                end if
            end if
            if (.not. cells%periodic(1) .or. (cx >= k .and. cx <= nx - 1 - k)) then
                ! consecutive cells of one row, clipped at a closed edge: one range
                n_segments = n_segments + 1
                first(n_segments) = cells%cell_start(1 + max(cx - k, 0) + nx * row)
                last(n_segments) = cells%cell_start(1 + min(cx + k, nx - 1) + nx * row + 1) - 1
                shift_x(n_segments) = 0.0_wp
                shift_y(n_segments) = sy
            else
                do dx_cell = -k, k
                    col = cx + dx_cell
                    sx = 0.0_wp
                    if (col < 0) then
                        col = col + nx
                        sx = -cells%period(1)
                    else if (col >= nx) then
                        col = col - nx
                        sx = cells%period(1)
                    end if
                    n_segments = n_segments + 1
                    first(n_segments) = cells%cell_start(1 + col + nx * row)
                    last(n_segments) = cells%cell_start(1 + col + nx * row + 1) - 1
                    shift_x(n_segments) = sx
                    shift_y(n_segments) = sy
                end do
            end if
        end do
    end subroutine neighbour_segments

    !> Cell holding the point (x, y) in the latest grid, or 0 outside it.
    pure integer function cell_of_point(cells, x, y)
        type(cell_list_t), intent(in) :: cells
        real(wp), intent(in) :: x, y
        real(wp) :: px, py
        integer :: cx, cy
        px = x
        py = y
        if (cells%periodic(1)) px = cells%box_lo(1) + modulo(px - cells%box_lo(1), cells%period(1))
        if (cells%periodic(2)) py = cells%box_lo(2) + modulo(py - cells%box_lo(2), cells%period(2))
        cell_of_point = 0
        if (px < cells%origin(1) .or. py < cells%origin(2)) return
        cx = int((px - cells%origin(1)) / cells%cell_width(1))
        cy = int((py - cells%origin(2)) / cells%cell_width(2))
        if (cx >= cells%n_cells(1) .or. cy >= cells%n_cells(2)) return
        cell_of_point = 1 + cx + cells%n_cells(1) * cy
    end function cell_of_point

end module sph_cell_list
