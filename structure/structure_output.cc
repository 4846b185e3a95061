#include "structure/structure_output.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace floe::structure
{
  using namespace dealii;

  namespace
  {
    /// sigma = lambda tr(eps) I + 2 mu eps; von Mises = sqrt(3/2 s:s).
    double von_mises(const Tensor<2, 3> &grad_u, double lambda, double mu)
    {
      const SymmetricTensor<2, 3> eps = symmetrize(grad_u);
      const SymmetricTensor<2, 3> sigma =
        lambda * trace(eps) * unit_symmetric_tensor<3>() + 2 * mu * eps;
      const SymmetricTensor<2, 3> s = deviator(sigma);
      return std::sqrt(1.5 * (s * s));
    }

    class VonMises : public DataPostprocessorScalar<3>
    {
    public:
      VonMises(double lambda, double mu)
        : DataPostprocessorScalar<3>("von_mises", update_gradients)
        , lambda_(lambda)
        , mu_(mu)
      {}
      void evaluate_vector_field(const DataPostprocessorInputs::Vector<3> &in,
                                 std::vector<dealii::Vector<double>>     &out) const override
      {
        for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
          {
            Tensor<2, 3> g;
            for (unsigned int c = 0; c < 3; ++c)
              g[c] = in.solution_gradients[q][c];
            out[q](0) = von_mises(g, lambda_, mu_);
          }
      }

    private:
      double lambda_, mu_;
    };

    dealii::Vector<double> to_deal(const Vector &x)
    {
      dealii::Vector<double> y(x.size());
      std::copy(x.begin(), x.end(), y.begin());
      return y;
    }
  } // namespace

  StructureOutput::StructureOutput(std::string directory, std::string basename)
    : directory_(std::move(directory))
    , basename_(std::move(basename))
  {
    std::filesystem::create_directories(directory_);
  }

  std::string StructureOutput::write(const Structure &s, double t)
  {
    std::ostringstream name;
    name << basename_ << "_" << std::setw(5) << std::setfill('0') << records_.size() << ".vtu";
    const dealii::Vector<double> u = to_deal(s.displacement()), v = to_deal(s.velocity());
    const VonMises               vm(s.parameters().lame_lambda(), s.parameters().lame_mu());
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
    DataOut<3> out;
    out.attach_dof_handler(s.dof_handler());
    out.add_data_vector(u, std::vector<std::string>(3, "displacement"),
                        DataOut<3>::type_dof_data, vector);
    out.add_data_vector(v, std::vector<std::string>(3, "velocity"), DataOut<3>::type_dof_data,
                        vector);
    out.add_data_vector(u, vm);
    out.build_patches(s.parameters().degree);
    {
      DataOutBase::VtkFlags flags(t, records_.size());
      out.set_flags(flags);
      std::ofstream f(directory_ + "/" + name.str());
      out.write_vtu(f);
    }
    records_.emplace_back(t, name.str());
    write_pvd();
    return name.str();
  }

  void StructureOutput::write_pvd() const
  {
    const std::string pvd = directory_ + "/" + basename_ + ".pvd";
    {
      std::ofstream f(pvd + ".tmp");
      DataOutBase::write_pvd_record(f, records_);
    }
    std::rename((pvd + ".tmp").c_str(), pvd.c_str());
  }

  void StructureOutput::restore_records(const Records &records)
  {
    records_ = records;
    write_pvd();
  }

  std::string write_modes(const Structure &s, const std::string &directory)
  {
    std::filesystem::create_directories(directory);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation> vector(
      3, DataComponentInterpretation::component_is_part_of_vector);
    DataOut<3> out;
    out.attach_dof_handler(s.dof_handler());
    std::vector<dealii::Vector<double>> shapes;
    for (const auto &phi : s.modes().shapes)
      shapes.push_back(to_deal(phi));
    for (std::size_t k = 0; k < shapes.size(); ++k)
      {
        std::ostringstream n;
        n << "mode_" << std::setw(2) << std::setfill('0') << k + 1 << "_" << std::fixed
          << std::setprecision(3) << s.modes().frequencies[k] << "Hz";
        out.add_data_vector(shapes[k], std::vector<std::string>(3, n.str()),
                            DataOut<3>::type_dof_data, vector);
      }
    out.build_patches(s.parameters().degree);
    const std::string file = directory + "/modes.vtu";
    std::ofstream     f(file);
    out.write_vtu(f);
    return file;
  }

  std::vector<double> von_mises_per_cell(const Structure &s, const Vector &u)
  {
    const auto       &fe = s.dof_handler().get_fe();
    const QGauss<3>   q(s.parameters().degree + 1);
    FEValues<3>       fv(fe, q, update_gradients);
    const FEValuesExtractors::Vector disp(0);
    std::vector<Tensor<2, 3>> grads(q.size());
    const dealii::Vector<double> ud = to_deal(u);
    std::vector<double>          out;
    for (const auto &cell : s.dof_handler().active_cell_iterators())
      {
        fv.reinit(cell);
        fv[disp].get_function_gradients(ud, grads);
        double sum = 0.0;
        for (const auto &g : grads)
          sum += von_mises(g, s.parameters().lame_lambda(), s.parameters().lame_mu());
        out.push_back(sum / grads.size());
      }
    return out;
  }
} // namespace floe::structure
