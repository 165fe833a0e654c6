!> Tait equation of state, p = B [(rho/rho0)^gamma - 1], B = rho0 c0^2 / gamma,
!> its inverse and the specific elastic energy it stores.
module sph_eos
    use sph_kinds, only: wp
    implicit none
    private

    public :: tait_pressure, tait_density, tait_elastic_energy

contains

    elemental real(wp) function tait_pressure(rho, rho0, c0, gamma)
        real(wp), intent(in) :: rho, rho0, c0, gamma
        real(wp) :: ratio_power
        ! the integer power (three multiplications) avoids pow() for water's gamma = 7
        if (gamma == 7.0_wp) then
            ratio_power = (rho / rho0)**7
        else
            ratio_power = (rho / rho0)**gamma
        end if
        tait_pressure = rho0 * c0 * c0 / gamma * (ratio_power - 1.0_wp)
    end function tait_pressure

    !> Inverse of tait_pressure; pressures below -B (cavitation) are clamped to a
    !> tiny positive density ratio so that the result stays finite.
    elemental real(wp) function tait_density(p, rho0, c0, gamma)
        real(wp), intent(in) :: p, rho0, c0, gamma
        real(wp) :: ratio
        ratio = max(1.0_wp + gamma * p / (rho0 * c0 * c0), 1.0e-6_wp)
        tait_density = rho0 * ratio**(1.0_wp / gamma)
    end function tait_density

    !> e(rho) = integral from rho0 to rho of p / rho'^2, per unit mass.
    elemental real(wp) function tait_elastic_energy(rho, rho0, c0, gamma)
        real(wp), intent(in) :: rho, rho0, c0, gamma
        real(wp) :: b
        b = rho0 * c0 * c0 / gamma
        tait_elastic_energy = b / rho0**gamma * (rho**(gamma - 1.0_wp) - rho0**(gamma - 1.0_wp)) &
            / (gamma - 1.0_wp) + b * (1.0_wp / rho - 1.0_wp / rho0)
    end function tait_elastic_energy

end module sph_eos
