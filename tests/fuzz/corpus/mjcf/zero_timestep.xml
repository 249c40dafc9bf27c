<mujoco><option timestep="0"/></mujoco>
