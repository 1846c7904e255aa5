# sim component
