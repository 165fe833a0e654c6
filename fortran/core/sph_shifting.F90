!> Particle shifting of the delta-plus SPH scheme (Sun et al. 2017, CMAME 315:25-49):
!> after each step every fluid particle is moved by
!>
!>     dr_i = -C Ma (2h)^2 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,
!>
!> R = 0.2, n = 4, summed over fluid and boundary particles, so that particles drift
!> from crowded to sparse places and the lattice stays ordered where the pressure is
!> negative. C Ma = dt U_max / (2 dx): the step's Courant number on the fastest fluid
!> particle, with Sun et al.'s h = 2 dx written out, so that the shift per step scales
!> with the flow's own speed (still water is not shifted) and with dx, whatever h/dx
!> (TrixiParticles' reading of the same formula, its PR 834). The velocity and density
!> are not corrected: the shift is O(dt U_max) a step.
!>
!> At a free surface the sum has no counterpart outside and would push particles out.
!> The surface is found from lambda (sph_free_surface). As in Sun et al. (their
!> eq. 10): a particle within a kernel support of one below LAMBDA_BULK loses the part
!> of its shift that points out of the fluid, along the renormalised colour gradient
!> n_i = -B_i^-1 sum_j grad_i W_ij V_j; one below LAMBDA_SPLASH (drops, jets one
!> particle thick) is not shifted.
!>
!> Beside a wall (a boundary particle within the support) the shift keeps only its
!> part along the nearest boundary particle's face, and none in a corner or where the
!> free surface meets the wall. The wall's gap to the fluid is set by the wall
!> pressure, and a shift that also set it fought the pressure: a perturbed still tank
!> gained kinetic energy without end; shifted up along the wall, the
!> contact line climbed it and the tank blew up.
module sph_shifting
    use sph_kinds, only: wp
    use sph_kernels, only: kernel_value, kernel_gradient_factor, kernel_support_factor
    use sph_scheme, only: scheme_t
    use sph_particles, only: particle_state_t, KIND_FLUID
    use sph_cell_list, only: cell_list_t, neighbour_segments, MAX_SEGMENTS
    use sph_free_surface, only: surface_measure, lattice_volume, LAMBDA_BULK, LAMBDA_SPLASH
    implicit none
    private

    public :: shift_particles

    real(wp), parameter :: SHIFT_R = 0.2_wp
    integer, parameter :: SHIFT_N = 4
    !> boundary neighbours whose normals' cosine is below this lie on two faces: a corner
    real(wp), parameter :: WALL_SAME_FACE = 0.9_wp

contains

    !> Shift the fluid particles; lo, hi: their bounding box, widened to the shifted
    !> positions. The neighbours are those of the step's cell sort, whose skin covers
    !> the predictor's motion: pairs that came closer than that are at the edge of the
    !> support, where the kernel and its gradient vanish.
    !> dt: the step just taken; max_speed: the fastest fluid particle after it.
    subroutine shift_particles(state, cells, scheme, dt, max_speed, lo, hi)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: dt, max_speed
        real(wp), intent(inout) :: lo(2), hi(2)
        integer :: k, i
        real(wp) :: lo_x, lo_y, hi_x, hi_y

        ! lambda of every fluid particle first: the second pass needs the neighbours'
        ! (real_scratch is free between sorts)
        call surface_measure(state, cells, scheme)
        call shift_vectors(state, cells, scheme, dt * max_speed / (2.0_wp * scheme%dx))

        lo_x = lo(1)
        lo_y = lo(2)
        hi_x = hi(1)
        hi_y = hi(2)
        !$omp parallel do default(none) shared(state) private(k, i) schedule(static) &
        !$omp reduction(min: lo_x, lo_y) reduction(max: hi_x, hi_y)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            state%x(i) = state%x(i) + state%shift_x(i)
            state%y(i) = state%y(i) + state%shift_y(i)
            lo_x = min(lo_x, state%x(i))
            lo_y = min(lo_y, state%y(i))
            hi_x = max(hi_x, state%x(i))
            hi_y = max(hi_y, state%y(i))
        end do
        !$omp end parallel do
        lo = [lo_x, lo_y]
        hi = [hi_x, hi_y]
    end subroutine shift_particles

    !> The shift of every fluid particle into shift_x, shift_y (which hold the normals
    !> of surface_measure on entry, read by each particle for itself only);
    !> courant_mach: C Ma of the header.
    subroutine shift_vectors(state, cells, scheme, courant_mach)
        type(particle_state_t), intent(inout) :: state
        type(cell_list_t), intent(in) :: cells
        type(scheme_t), intent(in) :: scheme
        real(wp), intent(in) :: courant_mach
        integer :: k, i, j, s, n_segments, nearest_wall
        integer :: first(MAX_SEGMENTS), last(MAX_SEGMENTS)
        real(wp) :: shift_x(MAX_SEGMENTS), shift_y(MAX_SEGMENTS)
        real(wp) :: h, support2, coefficient, w_dx, sx, sy, dx, dy, r2, r, f, weight
        real(wp) :: move_x, move_y, nearest_lambda, nearest_wall_r2, nx, ny, norm, along
        logical :: in_corner

        h = scheme%h
        support2 = (kernel_support_factor(scheme%kernel) * h)**2
        coefficient = courant_mach * (2.0_wp * h)**2
        w_dx = kernel_value(scheme%kernel, scheme%dx, h)
        !$omp parallel do default(none) schedule(static) &
        !$omp shared(state, cells, scheme, h, support2, coefficient, w_dx) &
        !$omp private(k, i, j, s, n_segments, first, last, shift_x, shift_y, sx, sy) &
        !$omp private(dx, dy, r2, r, f, weight, move_x, move_y, nearest_lambda) &
        !$omp private(nearest_wall, nearest_wall_r2, in_corner, nx, ny, norm, along)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            move_x = 0.0_wp
            move_y = 0.0_wp
            nearest_lambda = state%real_scratch(i)
            nearest_wall = 0
            nearest_wall_r2 = huge(1.0_wp)
            in_corner = .false.
#include "sph_stencil_pairs.inc"
                    if (j == i) cycle
                    r = sqrt(r2)
                    f = kernel_gradient_factor(scheme%kernel, r, h) &
                        * lattice_volume(state, scheme, j)
                    weight = 1.0_wp + SHIFT_R * (kernel_value(scheme%kernel, r, h) / w_dx)**SHIFT_N
                    move_x = move_x + weight * f * dx
                    move_y = move_y + weight * f * dy
                    nearest_lambda = min(nearest_lambda, state%real_scratch(j))
                    if (state%kind(j) /= KIND_FLUID) then
                        if (nearest_wall > 0) in_corner = in_corner .or. &
                            state%normal_x(j) * state%normal_x(nearest_wall) &
                            + state%normal_y(j) * state%normal_y(nearest_wall) < WALL_SAME_FACE
                        if (r2 < nearest_wall_r2) then
                            nearest_wall = j
                            nearest_wall_r2 = r2
                        end if
                    end if
                end do
            end do
            move_x = -coefficient * move_x
            move_y = -coefficient * move_y
            if (nearest_wall > 0) then
                ! beside a wall: along it only; none in a corner or where the free
                ! surface meets the wall (it would climb the wall)
                if (in_corner .or. nearest_lambda < LAMBDA_BULK) then
                    move_x = 0.0_wp
                    move_y = 0.0_wp
                else
                    nx = state%normal_x(nearest_wall)
                    ny = state%normal_y(nearest_wall)
                    along = move_x * nx + move_y * ny
                    move_x = move_x - along * nx
                    move_y = move_y - along * ny
                end if
            end if
            if (state%real_scratch(i) < LAMBDA_SPLASH) then
                move_x = 0.0_wp
                move_y = 0.0_wp
            else if (nearest_lambda < LAMBDA_BULK) then
                ! near the free surface: no shift out of the fluid
                nx = state%shift_x(i)
                ny = state%shift_y(i)
                norm = sqrt(nx * nx + ny * ny)
                if (norm > 0.0_wp) then
                    along = (move_x * nx + move_y * ny) / norm
                    if (along > 0.0_wp) then
                        move_x = move_x - along * nx / norm
                        move_y = move_y - along * ny / norm
                    end if
                else
                    move_x = 0.0_wp
                    move_y = 0.0_wp
                end if
            end if
            state%shift_x(i) = move_x
            state%shift_y(i) = move_y
        end do
        !$omp end parallel do
    end subroutine shift_vectors

end module sph_shifting
