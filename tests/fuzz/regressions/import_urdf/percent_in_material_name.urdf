<robot name='r'><link name='a'><visual><geometry><box size='1 1 1'/></geometry><material name='%n%s%n'><color rgba='1 x'/></material></visual></link></robot>
