<?xml version="1.0" encoding="UTF-8"?>
<!-- A 2-D SPH heat-diffusion plate, periodic in x, with a mirror wall in y, a held strip,
     a reduction and an advected tracer: the importer test compares this form's output with
     the hand-written heat.ntl beside it, file for file. -->
<simulation>
  <case>
    <workspace>
      <constants>
        <h value="0.1" />
        <rho0 value="1" />
        <mass value="rho0*h^2" />
        <alpha value="0.5" />
        <u value="0.3|0" />
      </constants>
      <variables>
        <dt value="2e-3" />
        <total value="0" />
        <hottest value="0" />
      </variables>
      <particle_system>
        <domain>
          <cell_size value="2*h" />
          <minimum value="0|0" />
          <maximum value="5|5" />
          <boundary value="periodic|symmetric" />
        </domain>
        <grid>
          <gid value="0" />
          <gpos value="0|0" />
          <gsize value="1|1" />
          <goffset value="0|0" />
          <gip_dist value="h|h" />
        </grid>
      </particle_system>
      <fields>
        <T value="if(gt(transpose(r)*e.i,0.5),1,0)" />
        <rho value="rho0" />
        <q value="0" />
        <s value="transpose(r)*e.j" symmetric="false" />
      </fields>
    </workspace>
    <equations>
      <laplacian value="q=sph.L0(T,mass,rho,Wp32220,2*h)" />
      <heat value="T=euler(T,alpha*q,dt)" condition="gt(transpose(r)*e.j,0.15)" />
      <tracer value="s=s+sph.X(s,mass,rho,Wp32220,2*h)*dt" />
      <move value="r=euler(r,u,dt)" />
      <total_heat value="total=fsum(T*mass)" />
      <max_heat value="hottest=fmax(T)" />
    </equations>
  </case>
  <parameter_space>
    <simulated_time value="0.05" />
    <print_interval value="0.01" />
    <confirm_on_exit value="0" />
    <output_format value="ASCII" />
  </parameter_space>
</simulation>
