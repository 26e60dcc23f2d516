<mujoco model="broken">
  <worldbody>
    <body name="b">
  </worldbody>
