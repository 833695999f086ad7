"""URDF chains of unit-mass links for the hostile-input tests (shared by their files)."""


def write_chain(path, links, name="chain"):
    """A chain of `links` links, 1 kg each, joined by links - 1 continuous y-axis joints."""
    inertial = ('<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" '
                'iyz="0" izz="0.01"/></inertial>')
    parts = [f'<robot name="{name}">']
    for i in range(links):
        parts.append(f'<link name="l{i}">{inertial}</link>')
        if i:
            parts.append(f'<joint name="j{i}" type="continuous"><parent link="l{i - 1}"/>'
                         f'<child link="l{i}"/><origin xyz="0 0 0.01"/><axis xyz="0 1 0"/></joint>')
    parts.append("</robot>")
    path.write_text("\n".join(parts))
    return path
