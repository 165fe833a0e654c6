!> Loads of the fluid on the boundary particles, from the fluid's rates alone.
!>
!> Fluid-fluid pair forces (pressure and artificial viscosity) are equal and opposite
!> and central, so they cancel in the fluid's total force and moment: what remains
!> of sum_i m_i (a_i - g) is the force of the boundary on the fluid, exactly. Its
!> reaction is the load on the boundary; the moment is about a given centre. With
!> all boundary particles moving as one rigid body (a tank), the power the body puts
!> into the fluid is -(F . U + Omega M), U the velocity of the centre.
module sph_loads
    use sph_kinds, only: wp
    use sph_particles, only: particle_state_t
    implicit none
    private

    public :: fluid_load

contains

    !> force(2): force of the fluid on the boundary; moment: its moment about centre
    !> (counter-clockwise positive). Reads du, dv at the current positions.
    subroutine fluid_load(state, gravity, centre, force, moment)
        type(particle_state_t), intent(in) :: state
        real(wp), intent(in) :: gravity(2), centre(2)
        real(wp), intent(out) :: force(2), moment
        real(wp) :: fx, fy, torque, ax, ay
        integer :: k, i
        fx = 0.0_wp
        fy = 0.0_wp
        torque = 0.0_wp
        !$omp parallel do default(none) shared(state, gravity, centre) private(k, i, ax, ay) &
        !$omp reduction(+: fx, fy, torque) schedule(static)
        do k = 1, state%n_fluid
            i = state%fluid_index(k)
            ax = state%m(i) * (state%du(i) - gravity(1))
            ay = state%m(i) * (state%dv(i) - gravity(2))
            fx = fx + ax
            fy = fy + ay
            torque = torque + (state%x(i) - centre(1)) * ay - (state%y(i) - centre(2)) * ax
        end do
        !$omp end parallel do
        force = [-fx, -fy]
        moment = -torque
    end subroutine fluid_load

end module sph_loads
