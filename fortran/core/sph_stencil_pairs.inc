! The head of every pair loop over a point's neighbours, written out in each pass so
! that its pair work stays inlined: the point's cell stencil (neighbour_segments), `do s`
! over its segments and `do j` over their particles, dx, dy = the point minus j's
! periodic image and r2 = dx^2 + dy^2, pairs beyond the support skipped. The pair work
! follows the include, which leaves both loops open (end do, end do).
! The includer declares cells, n_segments, first, last, shift_x, shift_y, s, j, sx, sy
! (but with STENCIL_SHIFT_LAST), dx, dy, r2 and support2. Options, set before including
! and cleared by it:
!   STENCIL_X, STENCIL_Y    the neighbours' position arrays (default state%x, state%y)
!   STENCIL_XI, STENCIL_YI  the point (default particle i's position)
!   STENCIL_CELL            its cell (default cells%cell_of(i))
!   STENCIL_CACHED          keep the stencil of cell segments_cell (0 before the loop)
!   STENCIL_SKIP_DRY        skip segments without fluid (state%fluid_before)
!   STENCIL_SHIFT_LAST      dx = (x_i - x_j) - shift, the rounding of brute-force checks
!                           (the passes take x_i - shift once per segment)
#ifndef STENCIL_X
#define STENCIL_X state%x
#define STENCIL_Y state%y
#endif
#ifndef STENCIL_XI
#define STENCIL_XI STENCIL_X(i)
#define STENCIL_YI STENCIL_Y(i)
#endif
#ifndef STENCIL_CELL
#define STENCIL_CELL cells%cell_of(i)
#endif
#ifdef STENCIL_CACHED
            ! particles of one cell are consecutive: their stencil is computed once
            if (STENCIL_CELL /= segments_cell) then
                segments_cell = STENCIL_CELL
                call neighbour_segments(cells, segments_cell, n_segments, first, last, &
                                        shift_x, shift_y)
            end if
#else
            call neighbour_segments(cells, STENCIL_CELL, n_segments, first, last, &
                                    shift_x, shift_y)
#endif
            do s = 1, n_segments
#ifdef STENCIL_SKIP_DRY
                ! dry cells add nothing to sums over the fluid: a wall far from the
                ! water costs no pair work
                if (state%fluid_before(last(s) + 1) == state%fluid_before(first(s))) cycle
#endif
#ifdef STENCIL_SHIFT_LAST
                do j = first(s), last(s)
                    dx = STENCIL_XI - STENCIL_X(j) - shift_x(s)
                    dy = STENCIL_YI - STENCIL_Y(j) - shift_y(s)
#else
                sx = STENCIL_XI - shift_x(s)
                sy = STENCIL_YI - shift_y(s)
                do j = first(s), last(s)
                    dx = sx - STENCIL_X(j)
                    dy = sy - STENCIL_Y(j)
#endif
                    r2 = dx * dx + dy * dy
                    if (r2 >= support2) cycle
#undef STENCIL_X
#undef STENCIL_Y
#undef STENCIL_XI
#undef STENCIL_YI
#undef STENCIL_CELL
#undef STENCIL_CACHED
#undef STENCIL_SKIP_DRY
#undef STENCIL_SHIFT_LAST
