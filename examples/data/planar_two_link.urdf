<?xml version="1.0"?>
<robot name="pedro">
<link name="base"/>
<link name="upper">
<inertial>
<origin xyz="0.3595141700404858 0 0"/>
<mass value="24.699999999999999"/>
<inertia ixx="0" ixy="0" ixz="0" iyy="0.22618083670715255" iyz="0" izz="0.22618083670715255"/>
</inertial>
</link>
<link name="fore">
<inertial>
<origin xyz="0.23181818181818181 0 0"/>
<mass value="11"/>
<inertia ixx="0" ixy="0" ixz="0" iyy="0.098863636363636348" iyz="0" izz="0.098863636363636348"/>
</inertial>
</link>
<link name="tool"/>
<joint name="shoulder" type="continuous">
<parent link="base"/>
<child link="upper"/>
<origin xyz="0 0 0"/>
<axis xyz="0 0 1"/>
</joint>
<joint name="elbow" type="revolute">
<parent link="upper"/>
<child link="fore"/>
<origin xyz="0.4 0 0"/>
<axis xyz="0 0 1"/>
<limit lower="-3" upper="3" effort="50" velocity="5"/>
</joint>
<joint name="flange" type="fixed">
<parent link="fore"/>
<child link="tool"/>
<origin xyz="0.3 0 0"/>
</joint>
</robot>
