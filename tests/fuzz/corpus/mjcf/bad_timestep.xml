<mujoco><option timestep="-1"/></mujoco>
